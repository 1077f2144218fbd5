// Camera upload on the GPU against OpenCV: a real chessboard photo (tests/data/calib/left01.jpg,
// OpenCV's sample, with OpenCV's own calibration of it, left_intrinsics.yml) goes through the
// camera upload as OpenCV's BGR rows, into the sRGB image the device samples, then is drawn both
// as it is and undistorted into an RGBA16F target:
//  - as it is: every pixel against the exact sRGB formula (IEC 61966-2-1) in double;
//  - undistorted: against cv::remap (INTER_LINEAR, BORDER_CONSTANT 0) of the photo decoded to
//    linear float on the CPU, with the same remap table: filtering in linear light on both sides.
// The photo is cropped to a 256x192 window right of and above the principal point (the camera
// matrix shifted with it, which describes the crop exactly): small for lavapipe, rows padded as a
// cv::Mat region has them, and barrel distortion pulls the window's left and bottom edges in from
// outside it, so the transparent-black border is checked too.
// cv::remap quantises sampling positions to 1/32 pixel (its fixed-point weight table); the table
// given to both sides is rounded to that grid first, so OpenCV's bilinear is exact and the
// comparison measures the device. Tolerances: for the decode, srgbDecodeTolerance of each pixel's
// level (camera_path.h); for undistortion the largest of those plus what a device's bilinear
// weights may be off by: Vulkan computes them with subTexelPrecisionBits of fraction, a weight off
// by up to 2^-bits per axis moves a blend of neighbours at most 1 apart by 2 x 2^-bits.
#include "apps/phantom-conformance/camera_path.h"
#include "apps/phantom-conformance/cases.h"
#include "engine/track/undistort_map.h"
#include "passes/camera_undistort.h"
#include "passes/fullscreen_image.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace phantom::conformance {

using namespace phantom::graph;

namespace {

constexpr int kCropX = 384, kCropY = 0, kCropWidth = 256, kCropHeight = 192;
constexpr VkFormat kTargetFormat = VK_FORMAT_R16G16B16A16_SFLOAT;

template <typename Call>
bool rejects(Call&& call) {
    try {
        call();
    } catch (const std::invalid_argument&) {
        return true;
    }
    return false;
}

}  // namespace

CaseResult runCameraUndistortMatchesOpenCv(vk::Context& context) {
    const std::filesystem::path photoPath = caseDataDirectory() / "calib" / "left01.jpg";
    const cv::Mat photo = cv::imread(photoPath.string(), cv::IMREAD_COLOR);
    if (photo.empty()) throw std::runtime_error("cannot read the photo '" + photoPath.string() + "'");
    track::Calibration calibration = track::readCalibration(caseDataDirectory() / "calib" / "left_intrinsics.yml");
    track::checkFrameSize(calibration, photoPath.string(), photo.cols, photo.rows);
    calibration.cameraMatrix(0, 2) -= kCropX;
    calibration.cameraMatrix(1, 2) -= kCropY;
    calibration.width = kCropWidth;
    calibration.height = kCropHeight;
    const cv::Mat crop = photo(cv::Rect(kCropX, kCropY, kCropWidth, kCropHeight));

    track::UndistortMap map = track::computeUndistortMap(calibration);
    for (float& position : map.sourcePositions) position = std::round(position * 32.0f) / 32.0f;

    const auto width = static_cast<uint32_t>(kCropWidth), height = static_cast<uint32_t>(kCropHeight);
    passes::CameraUpload upload(context, width, height, 2, passes::PixelLayout::BGR8);
    passes::FullscreenImagePass draw(context, kTargetFormat, 0, "camera_background");
    const VkFormat targets[] = {kTargetFormat};
    passes::CameraUndistortPass undistort(context, width, height, map.sourcePositions, targets);

    const std::vector<float> decoded = runCameraFrame(
        context, upload, crop.data, crop.step[0],
        [&](GraphBuilder& graph, ImageRef camera, ImageRef target) { return draw.add(graph, camera, target); });
    const std::vector<float> undistorted = runCameraFrame(
        context, upload, crop.data, crop.step[0],
        [&](GraphBuilder& graph, ImageRef camera, ImageRef target) { return undistort.add(graph, camera, target); });

    cv::Mat linear(kCropHeight, kCropWidth, CV_32FC4);
    double decodeError = 0, decodeExcess = -1.0;
    for (int y = 0; y < kCropHeight; ++y) {
        for (int x = 0; x < kCropWidth; ++x) {
            const cv::Vec3b bgr = crop.at<cv::Vec3b>(y, x);
            const cv::Vec4d rgba(srgbToLinear(bgr[2]), srgbToLinear(bgr[1]), srgbToLinear(bgr[0]), 1.0);
            linear.at<cv::Vec4f>(y, x) = cv::Vec4f(rgba);
            const size_t pixel = size_t(y) * kCropWidth + size_t(x);
            const double tolerance[4] = {srgbDecodeTolerance(bgr[2]), srgbDecodeTolerance(bgr[1]),
                                         srgbDecodeTolerance(bgr[0]), kHalfRounding};
            for (int c = 0; c < 4; ++c) {
                const double error = std::abs(decoded[4 * pixel + c] - rgba[c]);
                decodeError = std::max(decodeError, error);
                decodeExcess = std::max(decodeExcess, error - tolerance[c]);
            }
        }
    }

    cv::Mat positions(kCropHeight, kCropWidth, CV_32FC2, map.sourcePositions.data());
    cv::Mat reference;
    cv::remap(linear, reference, positions, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar::all(0));
    double undistortError = 0;
    size_t borderPixels = 0;
    for (int y = 0; y < kCropHeight; ++y) {
        for (int x = 0; x < kCropWidth; ++x) {
            const cv::Vec4f expected = reference.at<cv::Vec4f>(y, x);
            borderPixels += expected[3] < 1.0f ? 1 : 0;
            const size_t pixel = size_t(y) * kCropWidth + size_t(x);
            for (int c = 0; c < 4; ++c) {
                undistortError = std::max(undistortError, double(std::abs(undistorted[4 * pixel + c] - expected[c])));
            }
        }
    }

    // Bad input is refused with an error, never uploaded: a slot out of range, rows shorter than the
    // frame, no pixels, a table of the wrong size, a non-finite table entry, a target format the pass
    // was not built for.
    std::vector<float> badTable = map.sourcePositions;
    badTable[7] = std::numeric_limits<float>::quiet_NaN();
    const bool badInputRejected =
        rejects([&] { upload.write(2, crop.data, crop.step[0]); }) &&
        rejects([&] { upload.write(0, crop.data, size_t{width} * 3 - 1); }) &&
        rejects([&] { upload.write(0, nullptr, crop.step[0]); }) &&
        rejects([&] { passes::CameraUpload(context, width, height, 2, passes::PixelLayout::RGBA8,
                                           passes::cameraImageFormats(passes::PixelLayout::BGR8)[0]); }) &&
        rejects([&] { passes::CameraUndistortPass(context, width, height + 1, map.sourcePositions, targets); }) &&
        rejects([&] { passes::CameraUndistortPass(context, width, height, badTable, targets); }) &&
        rejects([&] {
            GraphBuilder graph;
            undistort.add(graph, upload.add(graph), graph.createImage("srgb", {VK_FORMAT_R8G8B8A8_SRGB, width, height, 1, false}));
        });

    const double weightStep = std::ldexp(1.0, -int(context.properties().limits.subTexelPrecisionBits));
    const double undistortTolerance = 2.0 * weightStep + maxSrgbDecodeTolerance();
    CaseResult result;
    result.error = undistortError;
    result.tolerance = undistortTolerance;
    result.passed = undistortError <= undistortTolerance && decodeExcess <= 0.0 && borderPixels > 0 &&
                    badInputRejected;
    result.detail = "left01.jpg crop " + std::to_string(kCropWidth) + "x" + std::to_string(kCropHeight) + " as " +
                    upload.format().name + ": undistort max abs error " + std::to_string(undistortError) +
                    " (linear), " + std::to_string(borderPixels) + " border px; decode max abs error " +
                    std::to_string(decodeError) + (decodeExcess <= 0.0 ? " (within each level's tolerance)" : " (OVER a level's tolerance)") + "; bad input " +
                    (badInputRejected ? "rejected" : "NOT rejected");
    return result;
}

}  // namespace phantom::conformance
