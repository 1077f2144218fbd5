// The camera image's format choice against devices described by what they sample: the hardware
// path wherever a device offers one, the channel order fixed by the view, never by the host.
#include "passes/camera_format.h"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

namespace {

using phantom::passes::CameraImageFormat;
using phantom::passes::chooseCameraImageFormat;
using phantom::passes::PixelLayout;

CameraImageFormat chooseAmong(PixelLayout layout, std::set<VkFormat> sampled) {
    return chooseCameraImageFormat(layout, [&](VkFormat format) { return sampled.count(format) > 0; });
}

TEST(CameraFormat, BgrRowsGoAsTheyAreWhereTheDeviceSamplesThreeByteBgr) {
    const CameraImageFormat f =
        chooseAmong(PixelLayout::BGR8, {VK_FORMAT_B8G8R8_SRGB, VK_FORMAT_B8G8R8A8_SRGB, VK_FORMAT_R8G8B8A8_SRGB});
    EXPECT_EQ(f.format, VK_FORMAT_B8G8R8_SRGB);
    EXPECT_EQ(f.bytesPerTexel, 3u);
    EXPECT_EQ(f.components.r, VK_COMPONENT_SWIZZLE_IDENTITY);
}

TEST(CameraFormat, ThreeByteRgbWithASwappedViewBeatsWidening) {
    const CameraImageFormat f =
        chooseAmong(PixelLayout::BGR8, {VK_FORMAT_R8G8B8_SRGB, VK_FORMAT_B8G8R8A8_SRGB, VK_FORMAT_R8G8B8A8_SRGB});
    EXPECT_EQ(f.format, VK_FORMAT_R8G8B8_SRGB);
    EXPECT_EQ(f.bytesPerTexel, 3u);
    EXPECT_EQ(f.components.r, VK_COMPONENT_SWIZZLE_B);
    EXPECT_EQ(f.components.b, VK_COMPONENT_SWIZZLE_R);
    EXPECT_EQ(f.components.a, VK_COMPONENT_SWIZZLE_ONE);
}

// lavapipe's case: no 3-byte format is sampled.
TEST(CameraFormat, WidenedToBgraWithoutThreeByteFormats) {
    const CameraImageFormat f = chooseAmong(PixelLayout::BGR8, {VK_FORMAT_B8G8R8A8_SRGB, VK_FORMAT_R8G8B8A8_SRGB});
    EXPECT_EQ(f.format, VK_FORMAT_B8G8R8A8_SRGB);
    EXPECT_EQ(f.bytesPerTexel, 4u);
    EXPECT_EQ(f.components.r, VK_COMPONENT_SWIZZLE_IDENTITY);
}

TEST(CameraFormat, RgbaWithASwappedViewIsTheLastResortForBgr) {
    const CameraImageFormat f = chooseAmong(PixelLayout::BGR8, {VK_FORMAT_R8G8B8A8_SRGB});
    EXPECT_EQ(f.format, VK_FORMAT_R8G8B8A8_SRGB);
    EXPECT_EQ(f.bytesPerTexel, 4u);
    EXPECT_EQ(f.components.r, VK_COMPONENT_SWIZZLE_B);
    EXPECT_EQ(f.components.a, VK_COMPONENT_SWIZZLE_IDENTITY);
}

TEST(CameraFormat, RgbaRowsGoIntoRgbaAsTheyAre) {
    const CameraImageFormat f = chooseAmong(PixelLayout::RGBA8, {VK_FORMAT_B8G8R8A8_SRGB, VK_FORMAT_R8G8B8A8_SRGB});
    EXPECT_EQ(f.format, VK_FORMAT_R8G8B8A8_SRGB);
    EXPECT_EQ(f.components.r, VK_COMPONENT_SWIZZLE_IDENTITY);
}

TEST(CameraFormat, EveryCandidateIsAnSrgbFormat) {
    for (PixelLayout layout : {PixelLayout::BGR8, PixelLayout::RGBA8}) {
        for (const CameraImageFormat& f : phantom::passes::cameraImageFormats(layout)) {
            EXPECT_TRUE(f.format == VK_FORMAT_B8G8R8_SRGB || f.format == VK_FORMAT_R8G8B8_SRGB ||
                        f.format == VK_FORMAT_B8G8R8A8_SRGB || f.format == VK_FORMAT_R8G8B8A8_SRGB)
                << f.name;
        }
    }
}

TEST(CameraFormat, ADeviceThatSamplesNoneIsAnErrorNamingTheLayout) {
    try {
        chooseAmong(PixelLayout::BGR8, {});
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("BGR8"), std::string::npos) << e.what();
    }
}

}  // namespace
