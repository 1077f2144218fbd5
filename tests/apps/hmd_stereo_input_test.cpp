// phantom-hmd's stereo input flags as a user meets them: the flags that need one another, and the
// errors for a calibration file or an eye that does not fit, before any device is touched.
#include "tests/apps/run_program.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;
using phantom::testing::freshDirectory;

const std::string kData = PHANTOM_TEST_DATA;
const std::string kLeft = " --input '" + kData + "/calib/left01.jpg'";
const std::string kRight = " --input-right '" + kData + "/calib/right01.jpg'";

// A scene with nothing but the demo's marker: the stereo input is checked when the run opens it.
phantom::testing::ProgramRun runHmd(const std::string& arguments, const fs::path& directory) {
    std::ofstream(directory / "scene.json")
        << R"({"version": 1, "input": "demo", "markers": {"family": "tag36h11", "tags": [{"id": 0, "size": 0.16}]}})";
    return phantom::testing::runProgram(PHANTOM_HMD_PATH, "--scene scene.json --stereo " + arguments, directory);
}

std::string matrix(int rows, int cols, const std::string& data) {
    return "!!opencv-matrix\n   rows: " + std::to_string(rows) + "\n   cols: " + std::to_string(cols) + "\n   dt: d\n   data: [ " + data + " ]\n";
}

// A 640x480 stereo calibration in OpenCV's format; `t` is T's data.
void writeCalibration(const fs::path& path, int width, const std::string& t = "-0.08, 0., 0.") {
    std::ofstream(path) << "%YAML:1.0\nimage_width: " << width << "\nimage_height: 480\n"
                        << "M1: " << matrix(3, 3, "535., 0., 340., 0., 535., 235., 0., 0., 1.") << "D1: " << matrix(1, 5, "0., 0., 0., 0., 0.")
                        << "M2: " << matrix(3, 3, "535., 0., 330., 0., 535., 240., 0., 0., 1.") << "D2: " << matrix(1, 5, "0., 0., 0., 0., 0.")
                        << "R: " << matrix(3, 3, "1., 0., 0., 0., 1., 0., 0., 0., 1.") << "T: " << matrix(3, 1, t);
}

TEST(PhantomHmdStereoInput, FlagsThatNeedEachOtherAreUsageErrors) {
    const fs::path dir = freshDirectory("hmd-stereo-flags");
    auto noStereo = phantom::testing::runProgram(PHANTOM_HMD_PATH, "--scene scene.json" + kLeft + kRight, dir);
    EXPECT_EQ(noStereo.exitCode, 2) << noStereo.output;
    EXPECT_NE(noStereo.output.find("--input-right"), std::string::npos) << noStereo.output;
    auto noCalibration = runHmd(kLeft + kRight, dir);
    EXPECT_EQ(noCalibration.exitCode, 2) << noCalibration.output;
    EXPECT_NE(noCalibration.output.find("needs --stereo-calibration FILE"), std::string::npos) << noCalibration.output;
    auto badLayout = runHmd(kLeft + " --input-layout top-bottom", dir);
    EXPECT_EQ(badLayout.exitCode, 2) << badLayout.output;
    auto twoCalibrations = runHmd(kLeft + kRight + " --stereo-calibration s.yml --calib c.yml", dir);
    EXPECT_EQ(twoCalibrations.exitCode, 2) << twoCalibrations.output;
    EXPECT_NE(twoCalibrations.output.find("excludes"), std::string::npos) << twoCalibrations.output;
    auto both = runHmd(kLeft + kRight + " --input-layout side-by-side", dir);
    EXPECT_EQ(both.exitCode, 2) << both.output;
    EXPECT_NE(both.output.find("--input-right cannot go with it"), std::string::npos) << both.output;
}

TEST(PhantomHmdStereoInput, ACalibrationOrAnEyeThatDoesNotFitIsNamed) {
    const fs::path dir = freshDirectory("hmd-stereo-fit");
    writeCalibration(dir / "narrow.yml", 320);
    auto narrow = runHmd(kLeft + kRight + " --stereo-calibration narrow.yml", dir);
    EXPECT_EQ(narrow.exitCode, 1) << narrow.output;
    EXPECT_NE(narrow.output.find("left01.jpg' is 640x480 but the stereo calibration 'narrow.yml' is for 320x480 per eye"), std::string::npos)
        << narrow.output;

    writeCalibration(dir / "zero.yml", 640, "0., 0., 0.");
    auto zero = runHmd(kLeft + kRight + " --stereo-calibration zero.yml", dir);
    EXPECT_EQ(zero.exitCode, 1) << zero.output;
    EXPECT_NE(zero.output.find("stereo calibration 'zero.yml': T has a zero baseline"), std::string::npos) << zero.output;

    auto missing = runHmd(kLeft + kRight + " --stereo-calibration nowhere.yml", dir);
    EXPECT_EQ(missing.exitCode, 1) << missing.output;
    EXPECT_NE(missing.output.find("nowhere.yml"), std::string::npos) << missing.output;

    // One 640x480 photo side by side is two 320x480 eyes, not the calibration's 640x480.
    writeCalibration(dir / "wide.yml", 640);
    auto halves = runHmd(kLeft + " --input-layout side-by-side --stereo-calibration wide.yml", dir);
    EXPECT_EQ(halves.exitCode, 1) << halves.output;
    EXPECT_NE(halves.output.find("each eye of the side-by-side input"), std::string::npos) << halves.output;
    EXPECT_NE(halves.output.find("is 320x480 but the stereo calibration 'wide.yml' is for 640x480"), std::string::npos) << halves.output;
}

}  // namespace
