// phantom-trace as a user runs it: detection JSON on a real photo, calibration from the chessboard
// set, a phantom traced around a detected tag, and the bad inputs.
#include "tests/apps/run_program.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

namespace {

using phantom::testing::freshDirectory;
using phantom::testing::runProgram;

const std::string kDuck = "'" PHANTOM_TEST_DATA "/apriltag/duckietown/test_image_multiple_01.png'";
const std::string kDuckCamera = " --fx 338.5633 --fy 338.9393 --cx 336.4550 --cy 230.4870 --tag-size 0.065";

TEST(PhantomTrace, DetectPrintsTagsWithBothPoseCandidates) {
    const auto dir = freshDirectory("trace-detect");
    auto run = runProgram(PHANTOM_TRACE_PATH, "detect --image " + kDuck + kDuckCamera + " --decimate 1", dir);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const nlohmann::json json = nlohmann::json::parse(run.output);
    ASSERT_GE(json["detections"].size(), 3u);
    for (const auto& d : json["detections"]) {
        EXPECT_EQ(d["corners"].size(), 4u);
        const auto& t = d["pose"]["translation"];
        const double distance = std::sqrt(t[0].get<double>() * t[0].get<double>() + t[1].get<double>() * t[1].get<double>() +
                                          t[2].get<double>() * t[2].get<double>());
        EXPECT_GT(t[2].get<double>(), 0.0);
        EXPECT_GT(distance, 0.1);
        EXPECT_LT(distance, 3.0);
        EXPECT_LE(d["pose"]["reprojection_error_px"].get<double>(), d["other_pose"]["reprojection_error_px"].get<double>());
    }
}

TEST(PhantomTrace, CalibrateWritesOpenCvsFormatWithinOnePercentOfTheReference) {
    const auto dir = freshDirectory("trace-calibrate");
    std::string images;
    for (int i : {1, 2, 3, 4, 5, 6, 7, 8, 9, 11, 12, 13, 14}) {
        images += std::string(" '" PHANTOM_TEST_DATA "/calib/left") + (i < 10 ? "0" : "") + std::to_string(i) + ".jpg'";
    }
    auto run = runProgram(PHANTOM_TRACE_PATH, "calibrate --board 9x6 --square 0.025" + images + " --out calib.yml", dir);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    cv::FileStorage file((dir / "calib.yml").string(), cv::FileStorage::READ);
    cv::Mat k;
    file["camera_matrix"] >> k;
    EXPECT_NEAR(k.at<double>(0, 0), 535.916, 5.36);
    EXPECT_NEAR(k.at<double>(1, 2), 235.571, 2.36);
    EXPECT_EQ(static_cast<int>(file["image_width"]), 640);
}

std::string calibSide(const std::string& side, const std::vector<int>& indices) {
    std::string images;
    for (int i : indices) images += std::string(" '" PHANTOM_TEST_DATA "/calib/") + side + (i < 10 ? "0" : "") + std::to_string(i) + ".jpg'";
    return images;
}

// The set's baseline from OpenCV's own stereoCalibrate (CALIB_FIX_INTRINSIC, our intrinsics, the
// same pairs; tests/track/stereo_chessboard_test.cpp compares the two solvers in full).
constexpr double kOpenCvSetBaseline = 0.08362;

TEST(PhantomTrace, CalibrateStereoWritesOpenCvsStereoFormat) {
    const auto dir = freshDirectory("trace-calibrate-stereo");
    const std::vector<int> pairs = {1, 2, 3, 4, 5, 6, 7, 8, 9, 11, 12, 13, 14};
    auto run = runProgram(PHANTOM_TRACE_PATH, "calibrate --stereo --board 9x6 --square 0.025 --left" + calibSide("left", pairs) +
                                                  " --right" + calibSide("right", pairs) + " --out stereo.yml",
                          dir);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("stereo calibrated from 13 of 13 pairs (0 skipped)"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("baseline 0.08"), std::string::npos) << run.output;
    cv::FileStorage file((dir / "stereo.yml").string(), cv::FileStorage::READ);
    cv::Mat m1, d1, m2, d2, r, t;
    file["M1"] >> m1;
    file["D1"] >> d1;
    file["M2"] >> m2;
    file["D2"] >> d2;
    file["R"] >> r;
    file["T"] >> t;
    EXPECT_EQ(m1.size(), cv::Size(3, 3));
    EXPECT_EQ(m2.size(), cv::Size(3, 3));
    EXPECT_EQ(d1.total(), 5u);
    EXPECT_EQ(d2.total(), 5u);
    EXPECT_EQ(r.size(), cv::Size(3, 3));
    ASSERT_EQ(t.total(), 3u);
    EXPECT_NEAR(cv::norm(t), kOpenCvSetBaseline, 0.01 * kOpenCvSetBaseline);
    EXPECT_LT(t.at<double>(0), 0.0) << "the right camera stands at +x of the left: T = -R C has x < 0";
    EXPECT_EQ(static_cast<int>(file["image_width"]), 640);
    EXPECT_EQ(static_cast<int>(file["image_height"]), 480);
}

TEST(PhantomTrace, CalibrateStereoBadInputs) {
    const auto dir = freshDirectory("trace-calibrate-stereo-bad");
    const std::string three = calibSide("left", {1, 2, 3}), threeRight = calibSide("right", {1, 2, 3});
    auto unequal = runProgram(PHANTOM_TRACE_PATH, "calibrate --stereo --left" + three + " --right" + calibSide("right", {1, 2}) + " --out s.yml", dir);
    EXPECT_EQ(unequal.exitCode, 2);
    EXPECT_NE(unequal.output.find("3 left and 2 right photos"), std::string::npos) << unequal.output;
    EXPECT_EQ(runProgram(PHANTOM_TRACE_PATH, "calibrate --left" + three + " --right" + threeRight + " --out s.yml", dir).exitCode, 2);
    EXPECT_EQ(runProgram(PHANTOM_TRACE_PATH, "calibrate --stereo --left" + three + " --out s.yml", dir).exitCode, 2);
    EXPECT_EQ(runProgram(PHANTOM_TRACE_PATH, "calibrate --out s.yml", dir).exitCode, 2);
    auto wrongBoard = runProgram(PHANTOM_TRACE_PATH, "calibrate --stereo --board 7x5 --left" + three + " --right" + threeRight + " --out s.yml", dir);
    EXPECT_EQ(wrongBoard.exitCode, 1);
    EXPECT_NE(wrongBoard.output.find("found in both images of 0 pair(s)"), std::string::npos) << wrongBoard.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "s.yml"));
}

TEST(PhantomTrace, APolygonOnATagsCornersBecomesTheTagsSquareInMetres) {
    const auto dir = freshDirectory("trace-phantom");
    auto detect = runProgram(PHANTOM_TRACE_PATH, "detect --image " + kDuck + kDuckCamera + " --decimate 1", dir);
    ASSERT_EQ(detect.exitCode, 0) << detect.output;
    const nlohmann::json detections = nlohmann::json::parse(detect.output);
    const nlohmann::json& first = detections["detections"][0];
    std::ostringstream polygon;
    for (const auto& c : first["corners"]) polygon << c[0].get<double>() << "," << c[1].get<double>() << " ";
    auto run = runProgram(PHANTOM_TRACE_PATH, "phantom --image " + kDuck + kDuckCamera + " --decimate 1 --polygon '" +
                                                  polygon.str() + "' --out tag.obj",
                          dir);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    std::ifstream obj(dir / "tag.obj");
    std::vector<cv::Point2d> vertices;
    for (std::string line; std::getline(obj, line);) {
        double x, y, z;
        if (std::sscanf(line.c_str(), "v %lf %lf %lf", &x, &y, &z) == 3) {
            vertices.emplace_back(x, y);
            EXPECT_EQ(z, 0.0);
        }
    }
    ASSERT_EQ(vertices.size(), 4u);
    // The corners of the 6.5 cm square about the tag's centre, up to the pose fit's residual: the
    // tag is about 20 px wide, so its 0.2 px reprojection error is about 0.7 mm on the plane.
    for (const cv::Point2d& v : vertices) {
        EXPECT_NEAR(std::abs(v.x), 0.0325, 1e-3);
        EXPECT_NEAR(std::abs(v.y), 0.0325, 1e-3);
    }
}

TEST(PhantomTrace, BadInputsAreClearErrors) {
    const auto dir = freshDirectory("trace-bad");
    cv::imwrite((dir / "blank.png").string(), cv::Mat(240, 320, CV_8UC1, cv::Scalar(200)));
    auto blank = runProgram(PHANTOM_TRACE_PATH, "detect --image blank.png --fx 300 --fy 300 --cx 160 --cy 120 --tag-size 0.1", dir);
    EXPECT_EQ(blank.exitCode, 1);
    EXPECT_NE(blank.output.find("no tag36h11 marker found in 'blank.png'"), std::string::npos) << blank.output;
    auto missing = runProgram(PHANTOM_TRACE_PATH, "detect --image nowhere.png --fx 300 --fy 300 --cx 160 --cy 120 --tag-size 0.1", dir);
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_NE(missing.output.find("nowhere.png"), std::string::npos);
    auto mismatch = runProgram(PHANTOM_TRACE_PATH,
                               "detect --image " + kDuck + " --calib '" PHANTOM_TEST_DATA "/calib/left_intrinsics.yml' --tag-size 0.065", dir);
    EXPECT_EQ(mismatch.exitCode, 0) << "the duckietown photo is 640x480 like the calibration";
    auto wrongSize = runProgram(PHANTOM_TRACE_PATH,
                                "detect --image blank.png --calib '" PHANTOM_TEST_DATA "/calib/left_intrinsics.yml' --tag-size 0.1", dir);
    EXPECT_EQ(wrongSize.exitCode, 1);
    EXPECT_NE(wrongSize.output.find("are 320x240 but the calibration is for 640x480"), std::string::npos) << wrongSize.output;
    auto bowTie = runProgram(PHANTOM_TRACE_PATH, "phantom --image " + kDuck + kDuckCamera +
                                                     " --decimate 1 --polygon '290,200 320,230 320,200 290,230' --out x.obj",
                             dir);
    EXPECT_EQ(bowTie.exitCode, 1);
    EXPECT_NE(bowTie.output.find("crosses itself"), std::string::npos) << bowTie.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "x.obj"));
    EXPECT_EQ(runProgram(PHANTOM_TRACE_PATH, "detect --image x.png --tag-size 0.1", dir).exitCode, 2);
    EXPECT_EQ(runProgram(PHANTOM_TRACE_PATH, "calibrate --board 9by6 a.jpg --out c.yml", dir).exitCode, 2);
}

}  // namespace
