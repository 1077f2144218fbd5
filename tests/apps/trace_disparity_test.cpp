// phantom-trace disparity as a user runs it: Middlebury's Aloe pair in, a float EXR out whose
// disparity agrees with the pair's ground truth, invalid pixels 0; each bad input a clear error
// with nothing written.
#include "tests/apps/run_program.h"
#include "tests/track/aloe_pair.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <gtest/gtest.h>

namespace {

using phantom::testing::freshDirectory;
using phantom::testing::runProgram;

cv::Mat readDisparityExr(const std::filesystem::path& path) {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i window = file.header().dataWindow();
    EXPECT_NE(file.header().channels().findChannel("Y"), nullptr);
    cv::Mat disparity(window.max.y - window.min.y + 1, window.max.x - window.min.x + 1, CV_32FC1, cv::Scalar(-1));
    Imf::FrameBuffer frame;
    frame.insert("Y", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(disparity.data), sizeof(float), sizeof(float) * size_t(disparity.cols)));
    file.setFrameBuffer(frame);
    file.readPixels(window.min.y, window.max.y);
    return disparity;
}

TEST(PhantomTraceDisparity, WritesAloesDisparityAsAFloatExr) {
    const auto dir = freshDirectory("trace-disparity");
    const phantom::testing::AloePair aloe = phantom::testing::loadAloe640x480(PHANTOM_TEST_DATA "/stereo/aloe");
    cv::imwrite((dir / "left.png").string(), aloe.left);
    cv::imwrite((dir / "right.png").string(), aloe.right);
    const auto run = runProgram(PHANTOM_TRACE_PATH, "disparity --left left.png --right right.png --max-disparity 128 --matcher sgbm --out d.exr", dir);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const cv::Mat disparity = readDisparityExr(dir / "d.exr");
    ASSERT_EQ(disparity.size(), aloe.truth.size());
    double smallest = 0, largest = 0;
    cv::minMaxLoc(disparity, &smallest, &largest);
    EXPECT_EQ(smallest, 0.0);  // invalid pixels are 0
    EXPECT_LT(largest, 128.0);
    const phantom::testing::DisparityError e = phantom::testing::measureDisparity(disparity, aloe.truth);
    EXPECT_LT(e.badFraction, 0.08) << run.output;
    EXPECT_GT(e.density, 0.5);
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << "temporary left behind: " << entry.path();
    }
}

TEST(PhantomTraceDisparity, BadInputsAreClearErrorsAndWriteNothing) {
    const auto dir = freshDirectory("trace-disparity-bad");
    cv::Mat noise(240, 320, CV_8UC1);
    cv::randu(noise, 0, 255);
    cv::imwrite((dir / "a.png").string(), noise);
    cv::imwrite((dir / "b.png").string(), noise);
    cv::imwrite((dir / "small.png").string(), cv::Mat(120, 160, CV_8UC1, cv::Scalar(9)));
    {
        std::ofstream text(dir / "text.png");
        text << "not an image";
    }
    struct Case {
        std::string arguments, message;
        int exitCode;
    };
    const std::vector<Case> cases = {
        {"--left nowhere.png --right b.png --max-disparity 64", "--left 'nowhere.png': no such file", 1},
        {"--left a.png --right nowhere.png --max-disparity 64", "--right 'nowhere.png': no such file", 1},
        {"--left text.png --right b.png --max-disparity 64", "--left 'text.png': not an image", 1},
        {"--left a.png --right small.png --max-disparity 64", "is 320x240 and --right 'small.png' is 160x120", 1},
        {"--left a.png --right b.png --max-disparity 320", "not less than the images' width 320", 1},
        {"--left a.png --right b.png --max-disparity 24", "positive multiple of 16", 2},
        {"--left a.png --right b.png --max-disparity 0", "positive multiple of 16", 2},
        {"--left a.png --right b.png --max-disparity -16", "--max-disparity", 2},
        {"--left a.png --right b.png --max-disparity 64 --matcher bm", "--matcher", 2},
        {"--left a.png --right b.png --max-disparity 64 --block-size 4", "odd number", 2},
        {"--left a.png --right b.png", "--max-disparity is required", 2},
    };
    for (const Case& c : cases) {
        const auto run = runProgram(PHANTOM_TRACE_PATH, "disparity " + c.arguments + " --out d.exr", dir);
        EXPECT_EQ(run.exitCode, c.exitCode) << c.arguments << "\n" << run.output;
        EXPECT_NE(run.output.find(c.message), std::string::npos) << c.arguments << "\n" << run.output;
        EXPECT_FALSE(std::filesystem::exists(dir / "d.exr")) << c.arguments;
    }
    const auto png = runProgram(PHANTOM_TRACE_PATH, "disparity --left a.png --right b.png --max-disparity 64 --out d.png", dir);
    EXPECT_EQ(png.exitCode, 2);
    EXPECT_NE(png.output.find("expected a .exr file"), std::string::npos) << png.output;
}

}  // namespace
