// The stereo calibration file: OpenCV's stereo fields read back as OpenCV itself stores them, the
// errors that name the file and the field, and the right eye's pose from the left's.
#include "engine/track/camera_projection.h"
#include "engine/track/stereo_calibration.h"

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include <fstream>

namespace phantom::track {
namespace {

namespace fs = std::filesystem;

fs::path tempFile(const std::string& name) { return fs::temp_directory_path() / ("phantom-stereo-" + name); }

// OpenCV's stereo_calib sample's M1/D1/M2/D2 of its left/right set (../shared/data/calib/intrinsics.yml),
// with an R and T of the kind stereoCalibrate gives for it.
const char* const kOpenCvStereo = R"(%YAML:1.0
image_width: 640
image_height: 480
M1: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 5.3480326845051309e+02, 0., 3.3568643204394891e+02, 0.,
       5.3480326845051309e+02, 2.4066183054066337e+02, 0., 0., 1. ]
D1: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ 2.9589439552724328e-01, -1.0354662043042675e+00, 0., 0., 0. ]
M2: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 5.3480326845051309e+02, 0., 3.3455744527912015e+02, 0.,
       5.3480326845051309e+02, 2.4205324573376600e+02, 0., 0., 1. ]
D2: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -1.6916358306948096e-01, -1.1214173641213163e-01, 0., 0., 0. ]
R: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 1., 0., 0., 0., 1., 0., 0., 0., 1. ]
T: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ -3.3e-02, 1.0e-04, 2.0e-04 ]
)";

void writeText(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

// kOpenCvStereo with one field's text replaced (or removed when `replacement` is empty).
std::string withField(const std::string& field, const std::string& replacement) {
    std::string text = kOpenCvStereo;
    const size_t start = text.find("\n" + field + ":") + 1;
    size_t end = text.find('\n', start);
    while (end + 1 < text.size() && text[end + 1] == ' ') end = text.find('\n', end + 1);
    text.replace(start, end + 1 - start, replacement.empty() ? "" : replacement + "\n");
    return text;
}

cv::Matx33d rotationAbout(const cv::Vec3d& axisAngle) {
    cv::Matx33d r;
    cv::Rodrigues(axisAngle, r);
    return r;
}

StereoCalibration sampleCalibration() {
    StereoCalibration c;
    c.left.cameraMatrix = cv::Matx33d(612.25, 0, 318.5, 0, 611.75, 241.125, 0, 0, 1);
    c.left.distortion = {0.1, -0.2, 0.001, -0.002, 0.05};
    c.right.cameraMatrix = cv::Matx33d(605.5, 0, 322.0625, 0, 606.0, 238.75, 0, 0, 1);
    c.right.distortion = {-0.05, 0.01, 0.0, 0.0003};
    c.left.width = c.right.width = 640;
    c.left.height = c.right.height = 480;
    c.rotation = rotationAbout({0.01, -0.02, 0.005});
    c.translation = cv::Vec3d(-0.0631, 0.0012, -0.0007);
    return c;
}

TEST(StereoCalibrationFile, ReadsOpenCvStereoFields) {
    const fs::path path = tempFile("opencv.yml");
    writeText(path, kOpenCvStereo);
    const StereoCalibration c = readStereoCalibration(path);
    EXPECT_EQ(c.left.width, 640);
    EXPECT_EQ(c.right.height, 480);
    EXPECT_DOUBLE_EQ(c.left.fx(), 5.3480326845051309e+02);
    EXPECT_DOUBLE_EQ(c.left.cx(), 3.3568643204394891e+02);
    EXPECT_DOUBLE_EQ(c.right.cx(), 3.3455744527912015e+02);
    EXPECT_DOUBLE_EQ(c.right.cy(), 2.4205324573376600e+02);
    ASSERT_EQ(c.left.distortion.size(), 5u);
    EXPECT_DOUBLE_EQ(c.left.distortion[1], -1.0354662043042675e+00);
    EXPECT_DOUBLE_EQ(c.right.distortion[0], -1.6916358306948096e-01);
    EXPECT_DOUBLE_EQ(c.translation[0], -0.033);
    EXPECT_NEAR(c.baseline(), std::sqrt(0.033 * 0.033 + 1e-8 + 4e-8), 1e-15);
}

// Written by us, read by OpenCV's own FileStorage, field by field; then read back by us.
TEST(StereoCalibrationFile, WritesWhatOpenCvReadsInYamlAndXml) {
    const StereoCalibration c = sampleCalibration();
    for (const char* extension : {".yml", ".xml"}) {
        const fs::path path = tempFile(std::string("roundtrip") + extension);
        writeStereoCalibration(path, c);
        cv::FileStorage file(path.string(), cv::FileStorage::READ);
        ASSERT_TRUE(file.isOpened()) << extension;
        cv::Mat m1, d2, r, t;
        file["M1"] >> m1;
        file["D2"] >> d2;
        file["R"] >> r;
        file["T"] >> t;
        EXPECT_EQ(static_cast<int>(file["image_width"]), 640);
        EXPECT_EQ(cv::norm(m1, cv::Mat(c.left.cameraMatrix), cv::NORM_INF), 0.0) << extension;
        EXPECT_EQ(cv::norm(d2.reshape(1, 4), cv::Mat(c.right.distortion, true), cv::NORM_INF), 0.0) << extension;
        EXPECT_EQ(cv::norm(r, cv::Mat(c.rotation), cv::NORM_INF), 0.0) << extension;
        EXPECT_EQ(t.rows * t.cols, 3) << extension;
        EXPECT_EQ(cv::norm(t.reshape(1, 3), cv::Mat(c.translation), cv::NORM_INF), 0.0) << extension;

        const StereoCalibration back = readStereoCalibration(path);
        EXPECT_EQ(back.right.distortion, c.right.distortion);
        EXPECT_EQ(cv::norm(cv::Mat(back.right.cameraMatrix), cv::Mat(c.right.cameraMatrix), cv::NORM_INF), 0.0);
        EXPECT_EQ(back.translation, c.translation);
    }
}

struct BadCase {
    std::string field;
    std::string replacement;  // empty: the field removed
    std::string expected;     // in the message, after the file name
};

TEST(StereoCalibrationFile, BadInputNamesTheFileAndTheField) {
    const std::vector<BadCase> cases = {
        {"M1", "", "has no M1"},
        {"D1", "", "has no D1"},
        {"M2", "", "has no M2"},
        {"D2", "", "has no D2"},
        {"R", "", "has no R"},
        {"T", "", "has no T"},
        {"image_width", "", "has no image_width"},
        {"image_height", "image_height: -480", "image_width and image_height must be positive"},
        {"R", "R: !!opencv-matrix\n   rows: 2\n   cols: 3\n   dt: d\n   data: [ 1., 0., 0., 0., 1., 0. ]", "R is 2x3, not 3x3"},
        {"T", "T: !!opencv-matrix\n   rows: 2\n   cols: 1\n   dt: d\n   data: [ 1., 0. ]", "T is 2x1, not 3x1"},
        {"M2", "M2: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ 534., 0., .nan, 0., 534., 242., 0., 0., 1. ]",
         "M2 has a value that is not finite"},
        {"T", "T: !!opencv-matrix\n   rows: 3\n   cols: 1\n   dt: d\n   data: [ .nan, 0., 0. ]", "T has a value that is not finite"},
        {"R", "R: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ 1.01, 0., 0., 0., 1., 0., 0., 0., 1. ]", "R is not a rotation"},
        {"R", "R: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ -1., 0., 0., 0., 1., 0., 0., 0., 1. ]", "R is not a rotation"},
        {"T", "T: !!opencv-matrix\n   rows: 3\n   cols: 1\n   dt: d\n   data: [ 0., 0., 0. ]", "T has a zero baseline"},
        {"D1", "D1: !!opencv-matrix\n   rows: 1\n   cols: 3\n   dt: d\n   data: [ 0., 0., 0. ]", "D1 has 3 values"},
        {"M1", "M1: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ -534., 0., 320., 0., 534., 240., 0., 0., 1. ]",
         "M1 has a non-positive focal length"},
        {"M1", "M1: 12", "M1 is not a matrix"},
    };
    for (const BadCase& bad : cases) {
        const fs::path path = tempFile("bad.yml");
        writeText(path, withField(bad.field, bad.replacement));
        try {
            readStereoCalibration(path);
            ADD_FAILURE() << bad.expected << ": no error";
        } catch (const CalibrationError& error) {
            const std::string message = error.what();
            EXPECT_NE(message.find(path.string()), std::string::npos) << message;
            EXPECT_NE(message.find(bad.expected), std::string::npos) << "expected '" << bad.expected << "' in: " << message;
        }
    }
    EXPECT_THROW(readStereoCalibration(tempFile("does-not-exist.yml")), CalibrationError);
    writeText(tempFile("garbage.yml"), "%YAML:1.0\n: : [\n");
    EXPECT_THROW(readStereoCalibration(tempFile("garbage.yml")), CalibrationError);
}

TEST(StereoCalibrationFile, RefusesToWriteWhatItWouldNotRead) {
    StereoCalibration c = sampleCalibration();
    c.translation = {0, 0, 0};
    const fs::path path = tempFile("refused.yml");
    fs::remove(path);
    EXPECT_THROW(writeStereoCalibration(path, c), CalibrationError);
    EXPECT_FALSE(fs::exists(path));
}

// The right eye's pose against first principles: a world point seen from the left and moved by
// [R|T] lands where the right pose puts it, and the two camera centres are |T| apart.
TEST(StereoPose, RightEyeFromLeftEye) {
    const StereoCalibration c = sampleCalibration();
    Pose left;
    left.rotation = rotationAbout({0.3, -1.1, 0.4});
    left.translation = cv::Vec3d(0.05, -0.1, 0.7);
    const Pose right = rightCameraFromWorld(c, left);
    const cv::Vec3d world(0.12, -0.03, 0.02);
    const cv::Vec3d inLeft = left.rotation * world + left.translation;
    const cv::Vec3d expected = c.rotation * inLeft + c.translation;
    EXPECT_LT(cv::norm(right.rotation * world + right.translation - expected), 1e-14);

    const cv::Vec3d leftCentre = -(left.rotation.t() * left.translation);
    const cv::Vec3d rightCentre = -(right.rotation.t() * right.translation);
    EXPECT_NEAR(cv::norm(rightCentre - leftCentre), cv::norm(c.translation), 1e-14);

    const glm::dmat4 view = rightViewFromLeftView(c, viewFromPose(left.rotation, left.translation));
    const glm::dvec4 p = view * glm::dvec4(world[0], world[1], world[2], 1.0);
    EXPECT_NEAR(p.x, expected[0], 1e-14);
    EXPECT_NEAR(p.y, expected[1], 1e-14);
    EXPECT_NEAR(p.z, expected[2], 1e-14);
    EXPECT_DOUBLE_EQ(p.w, 1.0);
}

}  // namespace
}  // namespace phantom::track
