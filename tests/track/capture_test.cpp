// Capture sources against frames written here with OpenCV: a still image, image sequences from
// index 0 and 1, a short MJPG video, the demo camera; and every bad input's error message.
#include "engine/track/capture.h"
#include "engine/track/demo_camera.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <filesystem>
#include <fstream>

#include <unistd.h>

namespace phantom::track {
namespace {

namespace fs = std::filesystem;

class CaptureTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("phantom_capture_test_" + std::to_string(::getpid()) + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    std::string path(const std::string& name) const { return (dir_ / name).string(); }

    fs::path dir_;
};

// A frame whose pixels say which frame it is: grey level 40 * (index + 1), one white pixel at (index, 0).
cv::Mat numberedFrame(int index, cv::Size size = {32, 24}) {
    cv::Mat frame(size, CV_8UC3, cv::Scalar::all(40.0 * (index + 1)));
    frame.at<cv::Vec3b>(0, index) = cv::Vec3b(255, 255, 255);
    return frame;
}

bool identical(const cv::Mat& a, const cv::Mat& b) {
    return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

void expectCaptureError(const std::string& spec, const std::vector<std::string>& fragments) {
    try {
        openCapture(spec);
        ADD_FAILURE() << spec << ": no error";
    } catch (const CaptureError& e) {
        const std::string message = e.what();
        for (const std::string& fragment : fragments) EXPECT_NE(message.find(fragment), std::string::npos) << "'" << message << "' lacks '" << fragment << "'";
    }
}

TEST_F(CaptureTest, StillImageGivesTheSameFrameOnEveryRead) {
    const cv::Mat frame = numberedFrame(2);
    ASSERT_TRUE(cv::imwrite(path("still.png"), frame));
    std::unique_ptr<CaptureSource> source = openCapture(path("still.png"));
    EXPECT_FALSE(source->live());
    EXPECT_EQ(source->frameSize(), frame.size());
    for (uint64_t i = 0; i < 3; ++i) {
        std::optional<CapturedFrame> read = source->read();
        ASSERT_TRUE(read.has_value());
        EXPECT_EQ(read->sequence, i);
        EXPECT_TRUE(identical(read->image, frame));
    }
}

TEST_F(CaptureTest, SequenceFromIndexOneEndsAfterTheLastFile) {
    for (int i = 1; i <= 3; ++i) ASSERT_TRUE(cv::imwrite(path(cv::format("img_%04d.png", i)), numberedFrame(i)));
    ASSERT_TRUE(cv::imwrite(path("img_0005.png"), numberedFrame(5)));  // after a gap: frame 4 is missing
    ASSERT_TRUE(cv::imwrite(path("img_05.png"), numberedFrame(6)));     // not the pattern's padding: not a frame
    std::unique_ptr<CaptureSource> source = openCapture(path("img_%04d.png"));
    EXPECT_FALSE(source->live());
    for (int i = 1; i <= 5; ++i) {
        std::optional<CapturedFrame> read = source->read();
        ASSERT_TRUE(read.has_value()) << i;
        EXPECT_EQ(read->sequence, static_cast<uint64_t>(i - 1));
        if (i == 4) {
            EXPECT_NE(read->missing.find(path("img_0004.png") + "' is missing"), std::string::npos) << read->missing;
            EXPECT_EQ(cv::countNonZero(read->image.reshape(1)), 0);
            EXPECT_EQ(read->image.size(), numberedFrame(1).size());
            continue;
        }
        EXPECT_TRUE(read->missing.empty()) << i;
        EXPECT_TRUE(identical(read->image, numberedFrame(i))) << i;
    }
    EXPECT_FALSE(source->read().has_value());
}

TEST_F(CaptureTest, SequenceFromIndexZeroWithoutPadding) {
    for (int i = 0; i < 12; ++i) ASSERT_TRUE(cv::imwrite(path("f" + std::to_string(i) + ".png"), numberedFrame(i)));
    std::unique_ptr<CaptureSource> source = openCapture(path("f%d.png"));
    int count = 0;
    while (std::optional<CapturedFrame> read = source->read()) {
        EXPECT_TRUE(identical(read->image, numberedFrame(count))) << count;
        ++count;
    }
    EXPECT_EQ(count, 12);
}

TEST_F(CaptureTest, VideoFileEndsAfterItsLastFrame) {
    const std::string file = path("clip.avi");
    const cv::Size size(64, 48);
    {
        cv::VideoWriter writer(file, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10, size);
        if (!writer.isOpened()) GTEST_SKIP() << "this OpenCV cannot write MJPG .avi files";
        for (int i = 0; i < 5; ++i) writer.write(numberedFrame(i, size));
    }
    std::unique_ptr<CaptureSource> source = openCapture(file);
    EXPECT_FALSE(source->live());
    EXPECT_EQ(source->frameSize(), size);
    int count = 0;
    while (std::optional<CapturedFrame> read = source->read()) {
        ASSERT_EQ(read->image.type(), CV_8UC3);
        // JPEG changes pixels a little, not the frame's grey level.
        EXPECT_NEAR(cv::mean(read->image)[1], 40.0 * (count + 1), 3.0) << count;
        EXPECT_EQ(read->sequence, static_cast<uint64_t>(count));
        ++count;
    }
    EXPECT_EQ(count, 5);
}

TEST_F(CaptureTest, AVideoCutShortGivesMissingFramesUpToItsHeaderCount) {
    const std::string file = path("cut.avi");
    const cv::Size size(64, 48);
    {
        cv::VideoWriter writer(file, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10, size);
        if (!writer.isOpened()) GTEST_SKIP() << "this OpenCV cannot write MJPG .avi files";
        cv::Mat noise(size, CV_8UC3);
        for (int i = 0; i < 30; ++i) {
            cv::randu(noise, 0, 255);  // incompressible: each frame takes its share of the file
            writer.write(noise);
        }
    }
    std::filesystem::resize_file(file, std::filesystem::file_size(file) / 2);
    std::unique_ptr<CaptureSource> source = openCapture(file);
    uint64_t readable = 0, missing = 0;
    while (std::optional<CapturedFrame> read = source->read()) {
        if (read->missing.empty()) {
            EXPECT_EQ(missing, 0u) << "a readable frame after the cut";
            ++readable;
        } else {
            EXPECT_NE(read->missing.find("of the 30 its header counts (the file is cut short)"), std::string::npos) << read->missing;
            EXPECT_EQ(read->image.size(), size);
            ++missing;
        }
    }
    EXPECT_GT(readable, 5u);
    EXPECT_LT(readable, 25u);
    EXPECT_EQ(readable + missing, 30u);
}

TEST_F(CaptureTest, DemoCameraIsDeterministicAndSized) {
    std::unique_ptr<CaptureSource> a = openCapture("demo:320x240");
    std::unique_ptr<CaptureSource> b = openCapture("demo:320x240");
    EXPECT_EQ(a->frameSize(), cv::Size(320, 240));
    EXPECT_EQ(openCapture("demo")->frameSize(), cv::Size(640, 480));
    for (int i = 0; i < 3; ++i) {
        const CapturedFrame fa = *a->read(), fb = *b->read();
        EXPECT_EQ(fa.image.type(), CV_8UC3);
        EXPECT_TRUE(identical(fa.image, fb.image)) << i;
        EXPECT_TRUE(identical(fa.image, renderDemoFrame(fa.sequence, {320, 240}))) << i;
    }
    const Calibration calibration = demoCalibration({320, 240});
    EXPECT_EQ(calibration.width, 320);
    EXPECT_EQ(calibration.height, 240);
}

TEST_F(CaptureTest, BadInputsNameTheInputAndTheProblem) {
    expectCaptureError(path("missing.png"), {path("missing.png"), "no such file"});
    std::ofstream(path("garbage.png")) << "not a png";
    expectCaptureError(path("garbage.png"), {path("garbage.png"), "not a readable image"});
    expectCaptureError(path("none_%03d.png"), {path("none_%03d.png"), "no file matches", path("none_000.png"), path("none_001.png")});
    expectCaptureError(path("two_%d_%d.png"), {"exactly one %d"});
    expectCaptureError(path("name_%s.png"), {path("name_%s.png"), "exactly one %d"});
    expectCaptureError(path("missing.avi"), {path("missing.avi"), "no such file"});
    std::ofstream(path("garbage.avi")) << "not a video at all";
    expectCaptureError(path("garbage.avi"), {path("garbage.avi"), "video"});
    expectCaptureError("cam:97", {"cam:97", "no camera", "/dev/video97"});
    expectCaptureError("cam:front", {"cam:front", "cam:N"});
    expectCaptureError("demo:12x12", {"demo:12x12", "64x64"});
    expectCaptureError("demo:big", {"demo:big", "demo:WxH"});
    expectCaptureError("", {"empty"});
}

TEST_F(CaptureTest, AnEmptyVideoIsAnError) {
    const std::string file = path("empty.avi");
    {
        cv::VideoWriter writer(file, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10, cv::Size(64, 48));
        if (!writer.isOpened()) GTEST_SKIP() << "this OpenCV cannot write MJPG .avi files";
    }
    if (!fs::exists(file)) GTEST_SKIP() << "OpenCV wrote no file for a video without frames";
    expectCaptureError(file, {file, "video"});
}

TEST_F(CaptureTest, ASequenceWhoseFramesChangeSizeIsAnError) {
    ASSERT_TRUE(cv::imwrite(path("s_0.png"), numberedFrame(0)));
    ASSERT_TRUE(cv::imwrite(path("s_1.png"), numberedFrame(1, {40, 30})));
    std::unique_ptr<CaptureSource> source = openCapture(path("s_%d.png"));
    ASSERT_TRUE(source->read().has_value());
    try {
        source->read();
        ADD_FAILURE() << "no error";
    } catch (const CaptureError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find(path("s_1.png")), std::string::npos) << message;
        EXPECT_NE(message.find("40x30"), std::string::npos) << message;
    }
}

}  // namespace
}  // namespace phantom::track
