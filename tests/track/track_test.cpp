// Calibration and AprilTag detection against real data: the umich photo's expected detections,
// and OpenCV's own reference calibration of its chessboard set.
#include "engine/track/calibration.h"
#include "engine/track/tag_detector.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

namespace phantom::track {
namespace {

namespace fs = std::filesystem;
const fs::path kData = PHANTOM_TEST_DATA;

struct Expected {
    int id;
    std::array<cv::Point2d, 4> corners;
};

std::vector<Expected> readExpected(const fs::path& path) {
    std::ifstream in(path);
    std::vector<Expected> expected;
    const std::regex line(R"((\d+), \(([-\d.]+) ([-\d.]+)\), \(([-\d.]+) ([-\d.]+)\), \(([-\d.]+) ([-\d.]+)\), \(([-\d.]+) ([-\d.]+)\))");
    for (std::string text; std::getline(in, text);) {
        std::smatch m;
        if (!std::regex_match(text, m, line)) continue;
        Expected e{std::stoi(m[1]), {}};
        for (int k = 0; k < 4; ++k) e.corners[k] = {std::stod(m[2 + 2 * k]), std::stod(m[3 + 2 * k])};
        expected.push_back(e);
    }
    return expected;
}

TEST(TagDetection, FindsEveryExpectedTagOfTheUmichPhotoWithinAQuarterPixel) {
    const fs::path dir = kData / "apriltag" / "umich_test";
    const std::vector<Expected> expected = readExpected(dir / "33369213973_9d9bb4cc96_c.txt");
    ASSERT_EQ(expected.size(), 12u);
    const cv::Mat gray = cv::imread((dir / "33369213973_9d9bb4cc96_c.jpg").string(), cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(gray.empty());
    DetectorSettings settings;  // FORMAT.md: library defaults but decimate 1 and no edge refinement
    settings.decimate = 1.0f;
    settings.refineEdges = false;
    const std::vector<TagDetection> found = TagDetector(settings).detect(gray);
    double worst = 0;
    for (const Expected& e : expected) {
        double best = 1e9;
        for (const TagDetection& d : found) {
            if (d.id != e.id) continue;
            double distance = 0;
            for (int k = 0; k < 4; ++k) {
                // The expected corners are apriltag's own output, half a pixel off OpenCV's convention.
                distance = std::max({distance, std::abs(d.corners[k].x + 0.5 - e.corners[k].x),
                                     std::abs(d.corners[k].y + 0.5 - e.corners[k].y)});
            }
            best = std::min(best, distance);
        }
        EXPECT_LT(best, 0.25) << "tag at (" << e.corners[0].x << ", " << e.corners[0].y << ")";
        worst = std::max(worst, best);
    }
    std::printf("umich: %zu found, the 12 expected within %.3f px\n", found.size(), worst);
}

TEST(TagDetection, RejectsBadSettingsAndImages) {
    DetectorSettings unknown;
    unknown.family = "tag99h99";
    EXPECT_THROW(TagDetector{unknown}, std::invalid_argument);
    DetectorSettings zero;
    zero.decimate = 0.0f;
    EXPECT_THROW(TagDetector{zero}, std::invalid_argument);
    TagDetector detector{DetectorSettings{}};
    EXPECT_THROW(detector.detect(cv::Mat(10, 10, CV_8UC3)), std::invalid_argument);
    EXPECT_TRUE(detector.detect(cv::Mat(64, 64, CV_8UC1, cv::Scalar(128))).empty());
}

TEST(Calibration, ChessboardCalibrationMatchesOpenCvsReferenceWithinOnePercent) {
    const Calibration reference = readCalibration(kData / "calib" / "left_intrinsics.yml");
    EXPECT_EQ(reference.width, 640);
    EXPECT_NEAR(reference.fx(), 535.916, 1e-3);
    std::vector<fs::path> images;
    for (int i : {1, 2, 3, 4, 5, 6, 7, 8, 9, 11, 12, 13, 14}) {
        images.push_back(kData / "calib" / (std::string("left") + (i < 10 ? "0" : "") + std::to_string(i) + ".jpg"));
    }
    std::vector<std::string> skipped;
    const Calibration calibration = calibrateFromChessboards(images, {9, 6, 0.025}, &skipped);
    std::printf("calibration: fx %.2f fy %.2f cx %.2f cy %.2f, RMS %.3f px, %zu image(s) skipped\n", calibration.fx(),
                calibration.fy(), calibration.cx(), calibration.cy(), calibration.rmsError, skipped.size());
    EXPECT_NEAR(calibration.fx(), reference.fx(), 0.01 * reference.fx());
    EXPECT_NEAR(calibration.fy(), reference.fy(), 0.01 * reference.fy());
    EXPECT_NEAR(calibration.cx(), reference.cx(), 0.01 * reference.cx());
    EXPECT_NEAR(calibration.cy(), reference.cy(), 0.01 * reference.cy());
    EXPECT_LT(calibration.rmsError, 1.0);
}

TEST(Calibration, RoundTripsThroughYamlAndXml) {
    Calibration c;
    c.cameraMatrix = cv::Matx33d(500, 0, 320, 0, 510, 240, 0, 0, 1);
    c.distortion = {-0.2, 0.05, 0.001, -0.002, 0.01};
    c.width = 640;
    c.height = 480;
    for (const char* name : {"phantom-calib.yml", "phantom-calib.xml"}) {
        const fs::path path = fs::temp_directory_path() / name;
        writeCalibration(path, c);
        const Calibration back = readCalibration(path);
        EXPECT_EQ(back.cameraMatrix, c.cameraMatrix);
        EXPECT_EQ(back.distortion, c.distortion);
        EXPECT_EQ(back.width, 640);
        EXPECT_EQ(back.height, 480);
    }
}

std::string errorOf(const std::string& text) {
    const fs::path path = fs::temp_directory_path() / "phantom-bad-calib.yml";
    std::ofstream(path) << text;
    try {
        readCalibration(path);
    } catch (const CalibrationError& error) {
        return error.what();
    }
    return "(read without error)";
}

TEST(Calibration, MalformedOrMismatchingCalibrationsAreClearErrors) {
    const std::string matrix = "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ 500., 0., 320., 0., 500., 240., 0., 0., 1. ]\n";
    EXPECT_NE(errorOf("%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\n").find("has no camera_matrix"), std::string::npos);
    EXPECT_NE(errorOf("%YAML:1.0\n---\n" + matrix).find("has no image_width/image_height"), std::string::npos);
    EXPECT_NE(errorOf("%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\n" + matrix +
                      "distortion_coefficients: !!opencv-matrix\n   rows: 3\n   cols: 1\n   dt: d\n   data: [ 0., 0., 0. ]\n")
                  .find("has 3 values"),
              std::string::npos);
    EXPECT_NE(errorOf("this: [is not: yaml").find("phantom-bad-calib.yml"), std::string::npos);
    EXPECT_THROW(readCalibration("/nonexistent/calib.yml"), CalibrationError);
    Calibration c;
    c.width = 640;
    c.height = 480;
    try {
        checkFrameSize(c, "cam:0", 1280, 720);
        FAIL();
    } catch (const CalibrationError& error) {
        EXPECT_STREQ(error.what(), "the frames of 'cam:0' are 1280x720 but the calibration is for 640x480");
    }
}

}  // namespace
}  // namespace phantom::track
