// Camera upload on the GPU against OpenCV: a real chessboard photo (tests/data/calib/left01.jpg,
// OpenCV's sample, with OpenCV's own calibration of it, left_intrinsics.yml) goes through the
// staging ring as OpenCV's BGR rows, is uploaded, then both linearised alone and undistorted.
//  - linearise: every pixel against the exact sRGB formula (IEC 61966-2-1) in double;
//  - undistort: against cv::remap (INTER_LINEAR, BORDER_CONSTANT 0) of the photo decoded to linear
//    float on the CPU, with the same remap table: filtering in linear light on both sides.
// The photo is cropped to a 256x192 window right of and above the principal point (the camera
// matrix shifted with it, which describes the crop exactly): small for lavapipe, rows padded as a
// cv::Mat region has them, and barrel distortion pulls the window's left and bottom edges in from
// outside it, so the transparent-black border is checked too.
// cv::remap quantises sampling positions to 1/32 pixel (its fixed-point weight table); the table
// given to both sides is rounded to that grid first, so OpenCV's bilinear is exact and the
// comparison measures the shader. Tolerances: one half-float step on [0.5, 1), 2^-11 = 4.88e-4
// (Vulkan lets a device round to half toward zero rather than to nearest), for linearise; 2e-3
// plus that for undistort.
#include "apps/phantom-conformance/cases.h"
#include "engine/track/undistort_map.h"
#include "passes/camera_linearize.h"
#include "passes/camera_staging_ring.h"
#include "passes/camera_undistort.h"
#include "passes/camera_upload.h"
#include "passes/readback.h"

#include <glm/gtc/packing.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace phantom::conformance {

using namespace phantom::graph;

namespace {

constexpr int kCropX = 384, kCropY = 0, kCropWidth = 256, kCropHeight = 192;
constexpr double kHalfRounding = 4.9e-4;  // 2^-11, rounded up

double srgbToLinear(double encoded) {
    return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}

template <typename Call>
bool rejects(Call&& call) {
    try {
        call();
    } catch (const std::invalid_argument&) {
        return true;
    }
    return false;
}

float halfAt(const vk::Buffer& buffer, size_t index) {
    return glm::unpackHalf1x16(static_cast<const uint16_t*>(buffer.mapped())[index]);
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
    const VkDeviceSize imageBytes = VkDeviceSize{width} * height * 8;
    passes::CameraStagingRing ring(context, width, height, 2);
    passes::CameraLinearizePass linearize(context);
    passes::CameraUndistortPass undistort(context, width, height, map.sourcePositions);
    vk::Buffer linearRead(context, {imageBytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::HostAccess::Readback, {}},
                          "linearised_readback");
    vk::Buffer undistortedRead(context, {imageBytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::HostAccess::Readback, {}},
                               "undistorted_readback");

    // One frame per path: both write "camera_linear", which one graph may hold only once.
    const auto runPath = [&](bool undistorted, const vk::Buffer& readback) {
        GraphBuilder graph;
        const ResourceRef encoded = passes::addCameraUpload(graph, ring.import(graph), width, height);
        const ResourceRef linear = undistorted ? undistort.add(graph, encoded) : linearize.add(graph, encoded, width, height);
        const ResourceRef readbackRef = graph.importBuffer("readback", imageBytes, readbackImport());
        graph.markOutput(passes::addReadback(graph, "readback", linear, readbackRef));
        Executor executor(context, 2);
        executor.setGraph(graph.take());
        const uint32_t slot = executor.beginFrame();
        ring.write(slot, crop.data, crop.step[0], passes::PixelLayout::BGR8);
        ring.bind(executor, slot);
        executor.bindBuffer(readbackRef.id, readback.handle());
        executor.submitFrame();
        executor.finish();
    };
    runPath(false, linearRead);
    runPath(true, undistortedRead);

    cv::Mat linear(kCropHeight, kCropWidth, CV_32FC4);
    double linearError = 0;
    for (int y = 0; y < kCropHeight; ++y) {
        for (int x = 0; x < kCropWidth; ++x) {
            const cv::Vec3b bgr = crop.at<cv::Vec3b>(y, x);
            const cv::Vec4f rgba(static_cast<float>(srgbToLinear(bgr[2] / 255.0)),
                                 static_cast<float>(srgbToLinear(bgr[1] / 255.0)),
                                 static_cast<float>(srgbToLinear(bgr[0] / 255.0)), 1.0f);
            linear.at<cv::Vec4f>(y, x) = rgba;
            const size_t pixel = size_t(y) * kCropWidth + size_t(x);
            for (int c = 0; c < 4; ++c) {
                linearError = std::max(linearError, double(std::abs(halfAt(linearRead, 4 * pixel + c) - rgba[c])));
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
                undistortError =
                    std::max(undistortError, double(std::abs(halfAt(undistortedRead, 4 * pixel + c) - expected[c])));
            }
        }
    }

    // Bad input is refused with an error, never uploaded: a slot out of range, rows shorter than the
    // frame, no pixels, a table of the wrong size, a non-finite table entry.
    std::vector<float> badTable = map.sourcePositions;
    badTable[7] = std::numeric_limits<float>::quiet_NaN();
    const bool badInputRejected =
        rejects([&] { ring.write(2, crop.data, crop.step[0], passes::PixelLayout::BGR8); }) &&
        rejects([&] { ring.write(0, crop.data, size_t{width} * 3 - 1, passes::PixelLayout::BGR8); }) &&
        rejects([&] { ring.write(0, crop.data, size_t{width} * 3, passes::PixelLayout::RGBA8); }) &&
        rejects([&] { ring.write(0, nullptr, crop.step[0], passes::PixelLayout::BGR8); }) &&
        rejects([&] { passes::CameraUndistortPass(context, width, height + 1, map.sourcePositions); }) &&
        rejects([&] { passes::CameraUndistortPass(context, width, height, badTable); });

    CaseResult result;
    result.error = undistortError;
    result.tolerance = 2e-3 + kHalfRounding;
    result.passed = undistortError <= result.tolerance && linearError <= kHalfRounding && borderPixels > 0 &&
                    badInputRejected;
    result.detail = "left01.jpg crop " + std::to_string(kCropWidth) + "x" + std::to_string(kCropHeight) +
                    ": undistort max abs error " + std::to_string(undistortError) + " (linear), " +
                    std::to_string(borderPixels) + " border px; linearise max abs error " +
                    std::to_string(linearError) + " (tolerance " + std::to_string(kHalfRounding) + "); bad input " +
                    (badInputRejected ? "rejected" : "NOT rejected");
    return result;
}

}  // namespace phantom::conformance
