// The shape check in front of OpenCV's FileStorage parsers: what OpenCV itself writes passes, and
// damaged text is refused with the file named (engine/track/storage_shape.h).
#include "engine/track/calibration.h"
#include "engine/track/storage_shape.h"
#include "engine/track/storage_text.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>

namespace phantom::track {
namespace {

std::string writtenByOpenCv(const std::string& extension) {
    cv::FileStorage file("calibration" + extension, cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
    file << "image_width" << 640 << "image_height" << 480;
    file << "camera_matrix" << cv::Mat(cv::Matx33d(535.9, 0, 342.3, 0, 535.9, 235.6, 0, 0, 1));
    file << "distortion_coefficients" << cv::Mat(cv::Matx<double, 1, 5>(-0.26, -0.04, 0.0018, -0.0003, 0.24));
    file << "per_view_reprojection_errors" << cv::Mat(cv::Mat::ones(13, 1, CV_32F));
    file << "calibration_time" << "Tue Dec 15 10:00:00 2026";
    return file.releaseAndGetString();
}

std::string refusal(const std::string& text) {
    try {
        checkStorageShape(text, "calibration 'x.yml'");
    } catch (const CalibrationError& error) {
        return error.what();
    }
    return "";
}

TEST(StorageShape, AcceptsWhatOpenCvWritesInYamlXmlAndJson) {
    for (const char* extension : {".yml", ".xml", ".json"}) {
        const std::string text = writtenByOpenCv(extension);
        EXPECT_EQ(refusal(text), "") << extension << ":\n" << text;
    }
}

TEST(StorageShape, AcceptsOpenCvsSampleCalibration) {
    std::ifstream file(std::string(PHANTOM_TEST_DATA) + "/calib/left_intrinsics.yml", std::ios::binary);
    ASSERT_TRUE(file);
    const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    EXPECT_EQ(refusal(text), "");
}

TEST(StorageShape, RefusesDamagedTextNamingTheFileAndTheLine) {
    const auto expectRefused = [](const std::string& text, const std::string& problem) {
        const std::string message = refusal(text);
        EXPECT_NE(message.find("calibration 'x.yml'"), std::string::npos) << message;
        EXPECT_NE(message.find(problem), std::string::npos) << "for\n" << text << "\ngot: " << message;
    };
    // The input that hung OpenCV's YAML parser (tests/fuzz, calibration).
    expectRefused("%YAML:1.0\n----e\n  s: --n: xx\n ---", "line 2 is not 'key: value'");
    expectRefused("%YAML:1.0\na:\n  b:\n    c: 1\n", "line 3 opens a map inside a map");
    expectRefused("%YAML:1.0\n  a: 1\n", "line 2 is indented where no map is open");
    expectRefused("%YAML:1.0\na: [ 1, 2,\n  3\n", "not closed by the end of the file");
    expectRefused("%YAML:1.0\na: [ 1, x ]\n", "holds 'x' in a list, not a number");
    expectRefused("%YAML:1.0\na: {b: 1}\n", "not a number, a word or a \"string\"");
    expectRefused("<?xml version=\"1.0\"?>\n<storage><a>1</a></storage>", "not <opencv_storage>");
    expectRefused("<opencv_storage><a>1</b></opencv_storage>", "</b> closes no open element");
    expectRefused("<opencv_storage><a><b><c>1</c></b></a></opencv_storage>", "nest deeper");
    expectRefused("<opencv_storage><a>1 &amp; 2</a></opencv_storage>", "'&'");
    expectRefused("<opencv_storage><a>1</a>", "<opencv_storage> is not closed");
    expectRefused("{\"a\": {\"b\": {\"c\": 1}}}", "'a.b' is not a number");
    expectRefused("{\"a\": 1", "is not valid JSON");
    expectRefused("  \n", "is empty");
}

TEST(StorageText, RefusesAControlByteAndAnOversizedFile) {
    const auto directory = std::filesystem::temp_directory_path() / "phantom_storage_text_test";
    std::filesystem::create_directories(directory);
    const auto nul = directory / "nul.yml";
    std::ofstream(nul, std::ios::binary) << std::string("<?xml version=\0\"1.0\"?>", 22);
    EXPECT_THROW(
        {
            try {
                openStorageText(nul, "calibration");
            } catch (const CalibrationError& error) {
                EXPECT_NE(std::string(error.what()).find("byte 14 is 0x00, a control character"), std::string::npos) << error.what();
                throw;
            }
        },
        CalibrationError);
    const auto large = directory / "large.yml";
    std::ofstream(large, std::ios::binary) << std::string(kMaxStorageTextBytes + 1, '#');
    EXPECT_THROW(openStorageText(large, "calibration"), CalibrationError);
    std::filesystem::remove_all(directory);
}

}  // namespace
}  // namespace phantom::track
