#include "engine/track/storage_text.h"

#include "engine/track/calibration.h"
#include "engine/track/storage_shape.h"

#include <cstdio>
#include <fstream>
#include <iterator>

namespace phantom::track {

cv::FileStorage openStorageText(const std::filesystem::path& path, const std::string& what) {
    const std::string name = path.string();
    std::error_code error;
    if (!std::filesystem::is_regular_file(path, error)) throw CalibrationError("cannot open " + what + " '" + name + "'");
    const auto size = std::filesystem::file_size(path, error);
    if (error) throw CalibrationError("cannot open " + what + " '" + name + "': " + error.message());
    if (size > kMaxStorageTextBytes) {
        throw CalibrationError(what + " '" + name + "' is " + std::to_string(size) + " bytes, more than the " +
                               std::to_string(kMaxStorageTextBytes) + " a calibration file may have");
    }
    std::ifstream stream(path, std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
    if (!stream.good() && !stream.eof()) throw CalibrationError("cannot read " + what + " '" + name + "'");
    // OpenCV's parsers take a NUL inside the text for its end and then read on past it (a SEGV in
    // FileStorage::open, found by tests/fuzz); no YAML, XML or JSON calibration holds a control byte.
    for (size_t i = 0; i < text.size(); ++i) {
        const auto byte = static_cast<unsigned char>(text[i]);
        if (byte < 0x20 && byte != '\t' && byte != '\n' && byte != '\r') {
            char code[8];
            std::snprintf(code, sizeof code, "0x%02X", byte);
            throw CalibrationError(what + " '" + name + "': byte " + std::to_string(i) + " is " + code +
                                   ", a control character, not text");
        }
    }
    checkStorageShape(text, what + " '" + name + "'");
    cv::FileStorage file;
    // OpenCV's parsers throw cv::Exception, and on some damaged files the standard library's
    // exceptions (std::length_error; found by tests/fuzz).
    try {
        file.open(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    } catch (const cv::Exception& exception) {
        throw CalibrationError("cannot parse " + what + " '" + name + "': " + exception.err);
    } catch (const std::exception& exception) {
        throw CalibrationError("cannot parse " + what + " '" + name + "': " + exception.what());
    }
    if (!file.isOpened()) throw CalibrationError("cannot parse " + what + " '" + name + "'");
    return file;
}

void checkStoredMatrixSize(const cv::FileNode& node, const std::string& where) {
    if (node.empty()) return;
    const bool sized = node.isMap() && node["rows"].isInt() && node["cols"].isInt() && static_cast<int>(node["rows"]) >= 1 &&
                       static_cast<int>(node["cols"]) >= 1 && static_cast<int>(node["rows"]) <= kMaxStoredMatrixSide &&
                       static_cast<int>(node["cols"]) <= kMaxStoredMatrixSide;
    if (!sized) {
        throw CalibrationError(where + " is not an opencv-matrix with rows and cols from 1 to " + std::to_string(kMaxStoredMatrixSide));
    }
}

}  // namespace phantom::track
