#include "tests/fuzz/fuzz_input.h"

#include "engine/track/calibration.h"

namespace phantom::fuzz {

Refusal readCalibrationInput(Bytes bytes) {
    try {
        track::readCalibration(writeInput(bytes, ".yml"));
    } catch (const track::CalibrationError& error) {
        return error.what();
    }
    return std::nullopt;
}

}  // namespace phantom::fuzz
