// Stereo input: the demo camera's right eye against the projection of R, T and the right
// intrinsics (the marker found in it by apriltag), two sources and side-by-side frames against the
// files they were written from, and the errors for eyes that do not fit the calibration.
#include "engine/track/stereo_capture.h"
#include "engine/track/tag_detector.h"

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <numbers>

namespace phantom::track {
namespace {

namespace fs = std::filesystem;

// A rig unlike the demo's default: a toed-in right camera with its own intrinsics.
StereoCalibration toedInRig(cv::Size size) {
    StereoCalibration c = demoStereoCalibration(size);
    c.right.cameraMatrix = cv::Matx33d(0.85 * size.width, 0, 0.47 * size.width, 0, 0.86 * size.width, 0.52 * size.height, 0, 0, 1);
    cv::Rodrigues(cv::Vec3d(0.01, -0.04, 0.02), c.rotation);
    c.translation = cv::Vec3d(-0.07, 0.003, 0.005);
    return c;
}

std::array<cv::Point2d, 4> expectedCorners(const Pose& cameraFromWorld, const Calibration& camera) {
    const std::array<cv::Point3d, 4> corners = tagCorners(kDemoTagSize);  // the world is the tag's frame
    std::array<cv::Point2d, 4> pixels;
    const cv::Matx33d& k = camera.cameraMatrix;
    for (size_t i = 0; i < corners.size(); ++i) {
        const cv::Vec3d x = cameraFromWorld.rotation * cv::Vec3d(corners[i].x, corners[i].y, corners[i].z) + cameraFromWorld.translation;
        pixels[i] = {k(0, 0) * x[0] / x[2] + k(0, 2), k(1, 1) * x[1] / x[2] + k(1, 2)};
    }
    return pixels;
}

TagDetection detectDemoTag(const cv::Mat& bgr) {
    cv::Mat gray;
    cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
    DetectorSettings settings;
    settings.decimate = 1;
    const std::vector<TagDetection> found = TagDetector(settings).detect(gray);
    EXPECT_EQ(found.size(), 1u);
    return found.empty() ? TagDetection{} : found.front();
}

TEST(StereoDemoCamera, RightEyeShowsTheMarkerWhereTheCalibrationSaysItIs) {
    const cv::Size size(640, 480);
    const StereoCalibration rig = toedInRig(size);
    std::unique_ptr<CaptureSource> camera = openStereoCapture({"demo", "", StereoLayout::TwoSources}, rig, "toed-in");
    EXPECT_EQ(camera->frameSize(), size);
    for (uint64_t sequence : {0u, 1u, 2u}) {
        const std::optional<CapturedFrame> frame = camera->read();
        ASSERT_TRUE(frame);
        ASSERT_EQ(frame->sequence, sequence);
        ASSERT_EQ(frame->right.size(), size);
        if (sequence == 1) continue;
        const Pose left = demoTruePose(sequence);
        const Pose right = rightCameraFromWorld(rig, left);
        const TagDetection inRight = detectDemoTag(frame->right);
        const std::array<cv::Point2d, 4> expected = expectedCorners(right, rig.right);
        const std::array<cv::Point2d, 4> leftEyes = expectedCorners(left, rig.left);
        for (size_t i = 0; i < 4; ++i) {
            EXPECT_LT(cv::norm(inRight.corners[i] - expected[i]), 0.5) << "frame " << sequence << " corner " << i;
            // The eyes genuinely differ: the left eye's projection is far from what the right shows.
            EXPECT_GT(cv::norm(inRight.corners[i] - leftEyes[i]), 20.0);
        }
        const TagDetection inLeft = detectDemoTag(frame->image);
        for (size_t i = 0; i < 4; ++i) EXPECT_LT(cv::norm(inLeft.corners[i] - leftEyes[i]), 0.5) << "left corner " << i;
    }
}

TEST(StereoDemoCamera, LeftEyeIsTheMonoDemoFrame) {
    const cv::Size size(320, 240);
    const StereoCalibration rig = demoStereoCalibration(size);
    EXPECT_DOUBLE_EQ(rig.baseline(), kDemoBaseline);
    const StereoImages eyes = renderDemoStereoFrame(5, rig);
    EXPECT_EQ(cv::norm(eyes.left, renderDemoFrame(5, size), cv::NORM_INF), 0.0);
    EXPECT_GT(cv::norm(eyes.left, eyes.right, cv::NORM_L1) / static_cast<double>(size.area()), 1.0);
}

TEST(StereoDemoCamera, RefusesWhatItCannotRender) {
    StereoCalibration rig = demoStereoCalibration({320, 240});
    rig.right.distortion[0] = 0.1;
    EXPECT_THROW(openStereoDemoCamera(rig), CaptureError);
    rig = demoStereoCalibration({320, 240});
    try {
        openStereoCapture({"demo:640x480", "", StereoLayout::TwoSources}, rig, "'rig.yml'");
        ADD_FAILURE() << "no error";
    } catch (const CaptureError& error) {
        EXPECT_NE(std::string(error.what()).find("'demo:640x480' is 640x480 but the stereo calibration 'rig.yml' is for 320x240"),
                  std::string::npos)
            << error.what();
    }
}

class StereoFiles : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("phantom-stereo-input-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    // A frame whose every pixel tells which eye and frame it is.
    static cv::Mat pattern(cv::Size size, int eye, int index) {
        cv::Mat image(size, CV_8UC3);
        for (int y = 0; y < size.height; ++y) {
            for (int x = 0; x < size.width; ++x) image.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uint8_t>(x), static_cast<uint8_t>(y), static_cast<uint8_t>(100 * eye + index));
        }
        return image;
    }
    std::string write(const std::string& name, const cv::Mat& image) const {
        const fs::path path = dir_ / name;
        cv::imwrite(path.string(), image);
        return path.string();
    }

    fs::path dir_;
};

TEST_F(StereoFiles, TwoSequencesGiveBothEyesOfEachIndex) {
    const cv::Size eye(96, 64);
    for (int i = 0; i < 3; ++i) {
        write("left_" + std::to_string(i) + ".png", pattern(eye, 0, i));
        write("right_" + std::to_string(i) + ".png", pattern(eye, 1, i));
    }
    fs::remove(dir_ / "right_2.png");  // the shorter side ends the stereo stream
    const StereoCalibration rig = demoStereoCalibration(eye);
    std::unique_ptr<CaptureSource> source =
        openStereoCapture({(dir_ / "left_%d.png").string(), (dir_ / "right_%d.png").string(), StereoLayout::TwoSources}, rig, "rig");
    for (int i = 0; i < 2; ++i) {
        const std::optional<CapturedFrame> frame = source->read();
        ASSERT_TRUE(frame);
        EXPECT_EQ(frame->sequence, static_cast<uint64_t>(i));
        EXPECT_EQ(cv::norm(frame->image, pattern(eye, 0, i), cv::NORM_INF), 0.0);
        EXPECT_EQ(cv::norm(frame->right, pattern(eye, 1, i), cv::NORM_INF), 0.0);
    }
    EXPECT_FALSE(source->read());
}

TEST_F(StereoFiles, SideBySideSplitsDownTheMiddle) {
    const cv::Size eye(80, 60);
    cv::Mat both;
    cv::hconcat(pattern(eye, 0, 7), pattern(eye, 1, 7), both);
    const std::string path = write("sbs.png", both);
    std::unique_ptr<CaptureSource> source = openStereoCapture({path, "", StereoLayout::SideBySide}, demoStereoCalibration(eye), "rig");
    EXPECT_EQ(source->frameSize(), eye);
    const std::optional<CapturedFrame> frame = source->read();
    ASSERT_TRUE(frame);
    EXPECT_TRUE(frame->image.isContinuous());
    EXPECT_EQ(cv::norm(frame->image, pattern(eye, 0, 7), cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(frame->right, pattern(eye, 1, 7), cv::NORM_INF), 0.0);
}

void expectError(const std::function<void()>& open, const std::string& expected) {
    try {
        open();
        ADD_FAILURE() << "no error; expected '" << expected << "'";
    } catch (const CaptureError& error) {
        EXPECT_NE(std::string(error.what()).find(expected), std::string::npos) << "expected '" << expected << "' in: " << error.what();
    }
}

TEST_F(StereoFiles, EyesThatDoNotFitAreNamed) {
    const cv::Size eye(80, 60);
    const std::string left = write("left.png", pattern(eye, 0, 0));
    const std::string right = write("right.png", pattern({82, 60}, 1, 0));
    const std::string odd = write("odd.png", pattern({161, 60}, 0, 0));
    const std::string wide = write("wide.png", pattern({320, 60}, 0, 0));
    const StereoCalibration rig = demoStereoCalibration(eye);
    expectError([&] { openStereoCapture({left, right, StereoLayout::TwoSources}, rig, "'rig.yml'"); },
                "the right input '" + right + "' is 82x60 but the stereo calibration 'rig.yml' is for 80x60 per eye");
    expectError([&] { openStereoCapture({odd, "", StereoLayout::SideBySide}, rig, "'rig.yml'"); }, "161x60: a side-by-side frame needs an even width");
    expectError([&] { openStereoCapture({wide, "", StereoLayout::SideBySide}, rig, "'rig.yml'"); },
                "each eye of the side-by-side input '" + wide + "' (320x60) is 160x60 but the stereo calibration 'rig.yml' is for 80x60");
    expectError([&] { openStereoCapture({left, right, StereoLayout::SideBySide}, rig, "'rig.yml'"); }, "cannot go with it");
    expectError([&] { openStereoCapture({left, "", StereoLayout::TwoSources}, rig, "'rig.yml'"); }, "needs a right input");
    expectError([&] { openStereoCapture({left, (dir_ / "none.png").string(), StereoLayout::TwoSources}, rig, "'rig.yml'"); }, "none.png");
}

}  // namespace
}  // namespace phantom::track
