// The error of a rendered frame against its ground truth (issue 11, point 2), in linear light
// (radiance 1 is white): PSNR (peak 1), mean absolute error over pixels and channels, and SSIM
// (Wang, Bovik, Sheikh & Simoncelli 2004) from OpenCV's quality module, its 11 x 11 Gaussian window
// and constants made for 8-bit levels, so both images are scaled by 255 for it; SSIM's per-pixel
// map is averaged over a region. Each for the whole frame and for three regions the truth marks:
// the virtual content, the real pixels it changed (shadows, light) and the real pixels it left as
// the camera's.
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace phantom::reference {

struct LinearImage {
    uint32_t width = 0, height = 0;
    std::vector<glm::vec3> rgb;  // row-major
};

enum class PixelRegion : uint8_t { UntouchedReal = 0, ChangedReal = 1, Virtual = 2 };

struct RegionError {
    size_t pixels = 0;
    double psnrDb = 0;  // +infinity when the region is identical; 0 when it is empty
    double ssim = 0;
    double mae = 0;
};

struct FrameError {
    RegionError frame, virtualContent, changedReal, untouchedReal;
};

// Throws std::invalid_argument when the sizes differ.
FrameError frameError(const LinearImage& output, const LinearImage& truth, const std::vector<PixelRegion>& regions);

}  // namespace phantom::reference
