// One input handed to one reader, as a fuzz target and the regression test both do it. Each
// function returns the reader's error message when the reader refused the input, nothing when it
// read it. Anything but the reader's declared error (a crash, a sanitizer report, another
// exception escaping) is a defect: libFuzzer stops on it, the regression test fails on it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>

namespace phantom::fuzz {

using Bytes = std::span<const uint8_t>;
using Refusal = std::optional<std::string>;

// The file each input is written to before a reader that takes a path reads it (one per process
// and extension, under the temporary directory): error messages must name it.
std::filesystem::path inputFile(const std::string& extension);
// Writes `bytes` to inputFile(extension) and returns its path.
std::filesystem::path writeInput(Bytes bytes, const std::string& extension);

// parseScene, as if the text were a file in apps/phantom-hmd/scenes (so the shipped scenes'
// relative paths resolve): SceneError.
Refusal readSceneInput(Bytes bytes);
// loadMesh of a file with this extension (".obj", ".ply", ".gltf"): MeshError.
Refusal readMeshInput(Bytes bytes, const std::string& extension);
// readBakeFile, then describe: BakeFileError.
Refusal readBakeInput(Bytes bytes);
// loadProbe of a file with this extension (".exr", ".hdr", ".pfm"): ProbeError.
Refusal readProbeInput(Bytes bytes, const std::string& extension);
// readCalibration of a .yml file: CalibrationError.
Refusal readCalibrationInput(Bytes bytes);
// readStereoCalibration of a .yml file: CalibrationError.
Refusal readStereoCalibrationInput(Bytes bytes);
// The command line of phantom-hmd, phantom-bake or phantom-trace (the first byte picks one, mod
// 3), one argument per line, parsed by that program's CLI11 set-up without running: CLI11's
// parse errors.
Refusal parseCommandLineInput(Bytes bytes);

}  // namespace phantom::fuzz
