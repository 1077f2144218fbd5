#include "tests/fuzz/fuzz_input.h"

#include "engine/track/calibration.h"
#include "engine/track/stereo_calibration.h"

namespace phantom::fuzz {

Refusal readCalibrationInput(Bytes bytes) {
    try {
        track::readCalibration(writeInput(bytes, ".yml"));
    } catch (const track::CalibrationError& error) {
        return error.what();
    }
    return std::nullopt;
}

Refusal readStereoCalibrationInput(Bytes bytes) {
    try {
        track::readStereoCalibration(writeInput(bytes, ".stereo.yml"));
    } catch (const track::CalibrationError& error) {
        return error.what();
    }
    return std::nullopt;
}

}  // namespace phantom::fuzz
