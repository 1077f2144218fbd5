// phantom-hmd --video and --frames-out (issue 10, point 3), run as a user would: the MP4 opens in
// OpenCV with the frame count and size asked for and its first frame is the first PNG of the same
// run within what video coding loses; the frame sequence ends in the frame --out writes; EXR
// frames hold the PNG's levels decoded to linear light (IEC 61966-2-1) within half precision; a
// run stopped by SIGINT leaves a playable video under its name and no temporary, one killed by
// SIGKILL nothing under the final name.
#include "tests/apps/run_program.h"
#include "tests/apps/signalled_program.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <OpenEXR/ImfArray.h>
#include <OpenEXR/ImfRgbaFile.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;
using phantom::testing::freshDirectory;
using phantom::testing::runProgram;

nlohmann::json readJson(const fs::path& path) {
    std::ifstream in(path);
    return nlohmann::json::parse(in);
}

std::vector<fs::path> temporariesIn(const fs::path& dir) {
    std::vector<fs::path> found;
    for (const auto& entry : fs::recursive_directory_iterator(dir)) {
        if (entry.path().filename().string().find(".tmp") != std::string::npos) found.push_back(entry.path());
    }
    return found;
}

// Every frame of the video, decoded.
std::vector<cv::Mat> decodeVideo(const fs::path& path) {
    cv::VideoCapture video(path.string(), cv::CAP_FFMPEG);
    std::vector<cv::Mat> frames;
    cv::Mat frame;
    while (video.isOpened() && video.read(frame)) frames.push_back(frame.clone());
    return frames;
}

// PSNR of the luma (BT.601 Y'), the measure video coding is judged by: both codecs store chroma
// at half resolution (4:2:0), which on the demo's saturated 8-pixel blue bar alone costs the RGB
// PSNR about 5 dB (docs/bench/video_output.md), whatever the bit rate.
double lumaPsnr(const cv::Mat& a, const cv::Mat& b) {
    cv::Mat ya, yb;
    cv::cvtColor(a, ya, cv::COLOR_BGR2GRAY);
    cv::cvtColor(b, yb, cv::COLOR_BGR2GRAY);
    return cv::PSNR(ya, yb);
}

TEST(HmdOutput, VideoHasTheFramesAskedForAndMatchesTheFrameSequence) {
    const fs::path dir = freshDirectory("hmd-output-video");
    const auto run = runProgram(PHANTOM_HMD_PATH,
                                "--device llvmpipe --size 640x480 --frames 8 --video video.mp4 --frames-out frames "
                                "--out out --stats stats.json",
                                dir);
    ASSERT_EQ(run.exitCode, 0) << run.output;

    const std::vector<cv::Mat> frames = decodeVideo(dir / "video.mp4");
    ASSERT_EQ(frames.size(), 8u);
    EXPECT_EQ(frames[0].cols, 640);
    EXPECT_EQ(frames[0].rows, 480);
    cv::VideoCapture video((dir / "video.mp4").string(), cv::CAP_FFMPEG);
    EXPECT_EQ(video.get(cv::CAP_PROP_FRAME_COUNT), 8.0);

    const cv::Mat first = cv::imread((dir / "frames" / "frame_000000.png").string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(first.empty());
    EXPECT_GE(lumaPsnr(frames[0], first), 40.0);
    EXPECT_GE(cv::PSNR(frames[0], first), 37.0);
    // The demo moves: a video of one frame repeated would match the first PNG too.
    const cv::Mat last = cv::imread((dir / "frames" / "frame_000007.png").string(), cv::IMREAD_COLOR);
    EXPECT_GT(lumaPsnr(frames[7], last), lumaPsnr(frames[7], first) + 3.0);

    // The sequence is in frame order: its last frame is the one --out writes.
    const cv::Mat outFrame = cv::imread((dir / "out" / "frame.png").string(), cv::IMREAD_UNCHANGED);
    const cv::Mat lastFull = cv::imread((dir / "frames" / "frame_000007.png").string(), cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(outFrame.empty());
    EXPECT_EQ(cv::norm(outFrame, lastFull, cv::NORM_INF), 0.0);
    EXPECT_FALSE(fs::exists(dir / "frames" / "frame_000008.png"));

    const nlohmann::json stats = readJson(dir / "stats.json");
    const nlohmann::json& written = stats.at("frame_output");
    EXPECT_EQ(written.at("frames_written"), 8);
    const std::string codec = written.at("outputs").at(0).at("codec");
    EXPECT_TRUE(codec == "h264" || codec == "mpeg4") << codec;
    EXPECT_TRUE(temporariesIn(dir).empty());
}

// Stereo frames stand side by side, view 0 left: each half is that view's --out image exactly.
TEST(HmdOutput, StereoFramesHoldTheViewsSideBySide) {
    const fs::path dir = freshDirectory("hmd-output-stereo");
    const auto run = runProgram(PHANTOM_HMD_PATH, "--device llvmpipe --stereo --size 64x48 --frames 2 --frames-out frames --out out", dir);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const cv::Mat pair = cv::imread((dir / "frames" / "frame_000001.png").string(), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(pair.cols, 128);
    ASSERT_EQ(pair.rows, 48);
    for (int view = 0; view < 2; ++view) {
        const cv::Mat eye = cv::imread((dir / "out" / ("frame_view" + std::to_string(view) + ".png")).string(), cv::IMREAD_UNCHANGED);
        ASSERT_EQ(eye.size(), cv::Size(64, 48));
        EXPECT_EQ(cv::norm(pair(cv::Rect(64 * view, 0, 64, 48)), eye, cv::NORM_INF), 0.0) << "view " << view;
    }
    const cv::Mat left = cv::imread((dir / "out" / "frame_view0.png").string(), cv::IMREAD_UNCHANGED);
    const cv::Mat right = cv::imread((dir / "out" / "frame_view1.png").string(), cv::IMREAD_UNCHANGED);
    EXPECT_GT(cv::norm(left, right, cv::NORM_INF), 0.0) << "the two views are the same image: the test would not see a swap";
}

float linearReference(uint8_t level) {
    const double c = level / 255.0;
    return static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}

TEST(HmdOutput, ExrFramesAreTheLinearOutputInHalfPrecision) {
    const fs::path dir = freshDirectory("hmd-output-exr");
    const auto run = runProgram(PHANTOM_HMD_PATH,
                                "--device llvmpipe --size 96x64 --frames 3 --frames-out frames --frames-format exr --out out",
                                dir);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const cv::Mat png = cv::imread((dir / "out" / "frame.png").string(), cv::IMREAD_UNCHANGED);  // BGRA
    ASSERT_EQ(png.type(), CV_8UC4);

    Imf::RgbaInputFile file((dir / "frames" / "frame_000002.exr").c_str());
    const Imath::Box2i window = file.dataWindow();
    const int width = window.max.x - window.min.x + 1, height = window.max.y - window.min.y + 1;
    ASSERT_EQ(width, 96);
    ASSERT_EQ(height, 64);
    Imf::Array2D<Imf::Rgba> pixels(height, width);
    file.setFrameBuffer(&pixels[0][0], 1, width);
    file.readPixels(window.min.y, window.max.y);

    // A half has an 11-bit significand: round to nearest is within 2^-11 of the value, relative
    // (absolute 2^-25 among the subnormals).
    auto withinHalf = [](float stored, float exact) {
        return std::abs(stored - exact) <= std::max(std::abs(exact) * 0x1p-11f, 0x1p-25f);
    };
    int mismatched = 0, brightDiffers = 0;
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const cv::Vec4b level = png.at<cv::Vec4b>(y, x);
            const Imf::Rgba& p = pixels[y][x];
            const float rgb[3] = {p.r, p.g, p.b};
            for (int c = 0; c < 3; ++c) {
                const uint8_t encoded = level[2 - c];
                if (!withinHalf(rgb[c], linearReference(encoded))) ++mismatched;
                if (encoded > 100 && std::abs(rgb[c] - encoded / 255.0f) > 0.05f) ++brightDiffers;
            }
            if (float(p.a) != level[3] / 255.0f) ++mismatched;
        }
    }
    EXPECT_EQ(mismatched, 0);
    // Linear, not the sRGB levels as they are: mid levels differ by far more than half precision.
    EXPECT_GT(brightDiffers, 0);
    EXPECT_TRUE(temporariesIn(dir).empty());
}

// phantom-hmd asked for far more frames than it renders, with --video; `signal` is sent once the
// run has rendered for a while (its context up, then 4 s: a first frame even on a loaded machine,
// as in hmd_signal_test.cpp) and the video's temporary holds data. Returns the wait status (-1: no
// exit within 90 s).
int runVideoAndSignal(const fs::path& dir, int signal) {
    const pid_t pid = phantom::testing::startInBackground({PHANTOM_HMD_PATH, "--device", "llvmpipe", "--size", "64x48", "--frames",
                                                           "10000000", "--video", "video.mp4", "--stats", "stats.json", "--out", "out"},
                                                          dir, dir / "log.txt");
    const auto start = std::chrono::steady_clock::now();
    phantom::testing::waitForText(dir / "log.txt", "device:", start, std::chrono::seconds(60));
    std::this_thread::sleep_for(std::chrono::seconds(4));
    bool encoding = false;
    for (const fs::path& temporary : temporariesIn(dir)) {
        std::error_code error;
        encoding = encoding || fs::file_size(temporary, error) > 0;
    }
    EXPECT_TRUE(encoding) << "no video temporary with data after the first frames:\n" << phantom::testing::readText(dir / "log.txt");
    return phantom::testing::signalAndWait(pid, signal, start, std::chrono::seconds(90));
}

TEST(HmdOutput, SigintLeavesAPlayableVideoUnderItsNameAndNoTemporary) {
    const fs::path dir = freshDirectory("hmd-output-sigint");
    const int status = runVideoAndSignal(dir, SIGINT);
    // It ended itself with 128 + SIGINT, not by the signal's default action.
    ASSERT_TRUE(WIFEXITED(status)) << status;
    EXPECT_EQ(WEXITSTATUS(status), 128 + SIGINT);
    const std::vector<cv::Mat> frames = decodeVideo(dir / "video.mp4");
    ASSERT_GT(frames.size(), 0u);
    EXPECT_EQ(frames[0].cols, 64);
    EXPECT_EQ(frames[0].rows, 48);
    const nlohmann::json stats = readJson(dir / "stats.json");
    EXPECT_EQ(frames.size(), stats.at("frame_output").at("frames_written").get<size_t>());
    EXPECT_EQ(frames.size(), stats.at("frames").get<size_t>());
    EXPECT_TRUE(temporariesIn(dir).empty());
}

TEST(HmdOutput, SigkillLeavesNothingUnderTheVideoName) {
    const fs::path dir = freshDirectory("hmd-output-sigkill");
    const int status = runVideoAndSignal(dir, SIGKILL);
    ASSERT_TRUE(WIFSIGNALED(status)) << status;
    EXPECT_EQ(WTERMSIG(status), SIGKILL);
    EXPECT_FALSE(fs::exists(dir / "video.mp4"));
}

TEST(HmdOutput, BadVideoNameIsAUsageError) {
    const fs::path dir = freshDirectory("hmd-output-bad");
    auto run = runProgram(PHANTOM_HMD_PATH, "--device llvmpipe --video video.avi", dir);
    EXPECT_EQ(run.exitCode, 2) << run.output;
    EXPECT_NE(run.output.find("video.avi"), std::string::npos) << run.output;
    run = runProgram(PHANTOM_HMD_PATH, "--device llvmpipe --size 63x48 --frames 2 --video video.mp4", dir);
    EXPECT_EQ(run.exitCode, 1) << run.output;
    EXPECT_NE(run.output.find("even width and height"), std::string::npos) << run.output;
    EXPECT_FALSE(fs::exists(dir / "video.mp4"));
    EXPECT_TRUE(temporariesIn(dir).empty());
}

}  // namespace
