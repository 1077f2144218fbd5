#include "engine/reference/frame_error.h"

#include <opencv2/quality/qualityssim.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace phantom::reference {

namespace {

cv::Mat scaledTo8BitRange(const LinearImage& image) {
    cv::Mat out(int(image.height), int(image.width), CV_32FC3);
    for (uint32_t y = 0; y < image.height; ++y) {
        for (uint32_t x = 0; x < image.width; ++x) {
            const glm::vec3 v = image.rgb[size_t{y} * image.width + x] * 255.0f;
            out.at<cv::Vec3f>(int(y), int(x)) = {v.x, v.y, v.z};
        }
    }
    return out;
}

struct Sums {
    size_t pixels = 0;
    double squared = 0, absolute = 0, ssim = 0;
    RegionError error() const {
        RegionError e;
        e.pixels = pixels;
        if (pixels == 0) return e;
        const double n = 3.0 * double(pixels);
        e.mae = absolute / n;
        e.psnrDb = squared > 0 ? 10.0 * std::log10(n / squared) : std::numeric_limits<double>::infinity();
        e.ssim = ssim / n;
        return e;
    }
};

}  // namespace

FrameError frameError(const LinearImage& output, const LinearImage& truth, const std::vector<PixelRegion>& regions) {
    const size_t pixels = size_t{truth.width} * truth.height;
    if (output.width != truth.width || output.height != truth.height || output.rgb.size() != pixels || truth.rgb.size() != pixels ||
        regions.size() != pixels) {
        throw std::invalid_argument("frame error: the output is " + std::to_string(output.width) + "x" + std::to_string(output.height) +
                                    ", the truth " + std::to_string(truth.width) + "x" + std::to_string(truth.height) +
                                    (regions.size() != pixels ? ", and the region mask is not the truth's size" : ""));
    }
    cv::Mat ssimMap;
    cv::quality::QualitySSIM::compute(scaledTo8BitRange(truth), scaledTo8BitRange(output), ssimMap);
    if (ssimMap.type() != CV_64FC3 || ssimMap.size() != cv::Size(int(truth.width), int(truth.height))) {
        throw std::runtime_error("frame error: OpenCV's SSIM gave a map of another type or size than this code reads");
    }
    Sums all, perRegion[3];
    for (size_t i = 0; i < pixels; ++i) {
        const cv::Vec3d s = ssimMap.at<cv::Vec3d>(int(i / truth.width), int(i % truth.width));
        Sums& region = perRegion[static_cast<size_t>(regions[i])];
        for (Sums* sums : {&all, &region}) {
            ++sums->pixels;
            for (int c = 0; c < 3; ++c) {
                const double d = double(output.rgb[i][c]) - double(truth.rgb[i][c]);
                sums->squared += d * d;
                sums->absolute += std::abs(d);
                sums->ssim += s[c];
            }
        }
    }
    return {all.error(), perRegion[size_t(PixelRegion::Virtual)].error(), perRegion[size_t(PixelRegion::ChangedReal)].error(),
            perRegion[size_t(PixelRegion::UntouchedReal)].error()};
}

}  // namespace phantom::reference
