// The error of a frame against its truth (engine/reference/frame_error.h) in closed cases: an
// identical frame, a constant offset in one region (MAE = d, PSNR = -20 log10 d), and SSIM between
// two constant images, where the contrast and structure terms are 1 and SSIM is the luminance term
// (2 a b + C1) / (a^2 + b^2 + C1), C1 = (0.01 x 255)^2, Wang et al.'s constant for 8-bit levels.
#include "engine/reference/frame_error.h"

#include <gtest/gtest.h>

#include <cmath>

namespace phantom::reference {
namespace {

LinearImage textured(uint32_t width, uint32_t height) {
    LinearImage image{width, height, {}};
    for (uint32_t y = 0; y < height; ++y) {
        for (uint32_t x = 0; x < width; ++x) {
            const float v = 0.2f + 0.3f * float((x * 7 + y * 13) % 10) / 10.0f;
            image.rgb.emplace_back(v, 0.5f * v, 0.25f + 0.5f * v);
        }
    }
    return image;
}

TEST(FrameError, AnIdenticalFrameHasNoError) {
    const LinearImage truth = textured(40, 30);
    const FrameError e = frameError(truth, truth, std::vector<PixelRegion>(40 * 30, PixelRegion::UntouchedReal));
    EXPECT_EQ(e.frame.pixels, 1200u);
    EXPECT_EQ(e.frame.mae, 0.0);
    EXPECT_TRUE(std::isinf(e.frame.psnrDb));
    EXPECT_NEAR(e.frame.ssim, 1.0, 1e-6);
    EXPECT_EQ(e.virtualContent.pixels, 0u);
    EXPECT_EQ(e.virtualContent.psnrDb, 0.0);
}

TEST(FrameError, AConstantOffsetInOneRegionIsItsMeanAbsoluteErrorAndPsnr) {
    const LinearImage truth = textured(40, 30);
    LinearImage output = truth;
    std::vector<PixelRegion> regions(40 * 30, PixelRegion::UntouchedReal);
    const float d = 0.05f;
    for (size_t i = 0; i < regions.size(); ++i) {
        if (i % 40 < 10) {
            regions[i] = PixelRegion::Virtual;
            output.rgb[i] += glm::vec3(d);
        } else if (i % 40 < 20) {
            regions[i] = PixelRegion::ChangedReal;
        }
    }
    const FrameError e = frameError(output, truth, regions);
    EXPECT_EQ(e.virtualContent.pixels, 300u);
    EXPECT_EQ(e.changedReal.pixels, 300u);
    EXPECT_EQ(e.untouchedReal.pixels, 600u);
    EXPECT_NEAR(e.virtualContent.mae, d, 1e-6);
    EXPECT_NEAR(e.virtualContent.psnrDb, -20 * std::log10(d), 1e-3);
    EXPECT_NEAR(e.frame.mae, d / 4, 1e-6);
    EXPECT_NEAR(e.frame.psnrDb, -10 * std::log10(d * d / 4), 1e-3);
    EXPECT_EQ(e.untouchedReal.mae, 0.0);
    EXPECT_LT(e.virtualContent.ssim, 1.0);
}

TEST(FrameError, SsimOfConstantImagesIsTheLuminanceTerm) {
    const double a = 0.4, b = 0.3, c1 = std::pow(0.01 * 255, 2);
    LinearImage truth{32, 32, std::vector<glm::vec3>(32 * 32, glm::vec3(float(a)))};
    LinearImage output{32, 32, std::vector<glm::vec3>(32 * 32, glm::vec3(float(b)))};
    const FrameError e = frameError(output, truth, std::vector<PixelRegion>(32 * 32, PixelRegion::ChangedReal));
    const double A = 255 * a, B = 255 * b;
    EXPECT_NEAR(e.changedReal.ssim, (2 * A * B + c1) / (A * A + B * B + c1), 1e-4);
    EXPECT_NEAR(e.frame.mae, a - b, 1e-6);
}

TEST(FrameError, ImagesOfDifferentSizesAreRefused) {
    EXPECT_THROW(frameError(textured(40, 30), textured(30, 40), std::vector<PixelRegion>(1200)), std::invalid_argument);
}

}  // namespace
}  // namespace phantom::reference
