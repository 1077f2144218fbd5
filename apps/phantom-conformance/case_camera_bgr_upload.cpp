// Every way a camera frame reaches the sRGB camera image, against the sRGB formula (IEC 61966-2-1,
// within srgbDecodeTolerance of each pixel's level): OpenCV's BGR
// rows (with row padding) into each BGR format of passes/camera_format.h the device samples,
// 3-byte or widened to 4, with the channel order the format's own or swapped by the image view;
// and RGBA rows into R8G8B8A8_SRGB. The test image has a different pattern in each channel (red a
// horizontal ramp, green a vertical one, blue a checkerboard), so a swapped or dropped channel is
// far outside the tolerance: the case checks that too, by measuring each result against the frame
// with red and blue swapped, which must miss by at least a tenth.
#include "apps/phantom-conformance/camera_path.h"
#include "apps/phantom-conformance/cases.h"
#include "passes/fullscreen_image.h"

#include <cmath>
#include <string>

namespace phantom::conformance {

using namespace phantom::graph;

namespace {

constexpr uint32_t kWidth = 96, kHeight = 64;
constexpr size_t kPadding = 5;  // bytes after each row, as a cv::Mat region has them

struct Rgb {
    uint8_t r, g, b;
};

Rgb pixelAt(uint32_t x, uint32_t y) {
    return {static_cast<uint8_t>(x * 255 / (kWidth - 1)), static_cast<uint8_t>(255 - y * 255 / (kHeight - 1)),
            static_cast<uint8_t>(((x / 8 + y / 8) % 2) ? 230 : 20)};
}

struct Errors {
    double straight = 0;  // against the frame
    double excess = 0;    // the most by which `straight` exceeds the level's decode tolerance (<= 0: within)
    double swapped = 0;   // against the frame with red and blue swapped
};

Errors measure(const std::vector<float>& rgba) {
    Errors e;
    e.excess = -1.0;
    for (uint32_t y = 0; y < kHeight; ++y) {
        for (uint32_t x = 0; x < kWidth; ++x) {
            const Rgb p = pixelAt(x, y);
            const float* got = &rgba[4 * (size_t{y} * kWidth + x)];
            const double expected[4] = {srgbToLinear(p.r), srgbToLinear(p.g), srgbToLinear(p.b), 1.0};
            const double tolerance[4] = {srgbDecodeTolerance(p.r), srgbDecodeTolerance(p.g), srgbDecodeTolerance(p.b),
                                         kHalfRounding};
            const double swapped[4] = {expected[2], expected[1], expected[0], 1.0};
            for (int c = 0; c < 4; ++c) {
                const double error = std::abs(got[c] - expected[c]);
                e.straight = std::max(e.straight, error);
                e.excess = std::max(e.excess, error - tolerance[c]);
                e.swapped = std::max(e.swapped, std::abs(got[c] - swapped[c]));
            }
        }
    }
    return e;
}

}  // namespace

CaseResult runCameraBgrUploadEveryFormat(vk::Context& context) {
    std::vector<uint8_t> bgr((kWidth * 3 + kPadding) * kHeight, 0x5A);
    std::vector<uint8_t> rgba(size_t{kWidth} * 4 * kHeight);
    for (uint32_t y = 0; y < kHeight; ++y) {
        for (uint32_t x = 0; x < kWidth; ++x) {
            const Rgb p = pixelAt(x, y);
            uint8_t* b = &bgr[y * (kWidth * 3 + kPadding) + 3 * x];
            b[0] = p.b, b[1] = p.g, b[2] = p.r;
            uint8_t* a = &rgba[4 * (size_t{y} * kWidth + x)];
            a[0] = p.r, a[1] = p.g, a[2] = p.b, a[3] = 255;
        }
    }
    passes::FullscreenImagePass draw(context, VK_FORMAT_R16G16B16A16_SFLOAT, 0, "camera_background");
    const auto drawInto = [&](GraphBuilder& graph, ImageRef camera, ImageRef target) {
        return draw.add(graph, camera, target);
    };

    CaseResult result;
    result.tolerance = maxSrgbDecodeTolerance();
    result.passed = true;
    size_t swizzledViews = 0, formats = 0;
    const auto check = [&](passes::PixelLayout layout, const passes::CameraImageFormat& format, const uint8_t* pixels,
                           size_t rowBytes) {
        passes::CameraUpload upload(context, kWidth, kHeight, 2, layout, format);
        const Errors e = measure(runCameraFrame(context, upload, pixels, rowBytes, drawInto));
        const bool ok = e.excess <= 0.0 && e.swapped >= 0.1;
        result.passed = result.passed && ok;
        result.error = std::max(result.error, e.straight);
        result.detail += std::string(result.detail.empty() ? "" : "; ") + format.name + " " + std::to_string(e.straight) +
                         " (swapped " + std::to_string(e.swapped) + ")" + (ok ? "" : " FAILED");
        ++formats;
        if (format.components.r != VK_COMPONENT_SWIZZLE_IDENTITY) ++swizzledViews;
    };
    for (const passes::CameraImageFormat& format : passes::cameraImageFormats(passes::PixelLayout::BGR8)) {
        if (passes::samplesCameraFormat(context, format.format)) {
            check(passes::PixelLayout::BGR8, format, bgr.data(), kWidth * 3 + kPadding);
        }
    }
    check(passes::PixelLayout::RGBA8, passes::cameraImageFormats(passes::PixelLayout::RGBA8)[0], rgba.data(),
          size_t{kWidth} * 4);
    // R8G8B8A8_SRGB is a format every Vulkan device samples, so the swapped view is always tried.
    result.passed = result.passed && swizzledViews > 0;
    result.detail = std::to_string(formats) + " formats, " + std::to_string(swizzledViews) +
                    " with a swapped view: " + result.detail;
    return result;
}

}  // namespace phantom::conformance
