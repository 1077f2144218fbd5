// Every input the fuzzers found a defect with (tests/fuzz/regressions/<target>/), fed again to its
// reader: each must now be refused with the reader's own error, naming the file it read, and with
// the problem a NAME.expect file beside the input states (when there is one). docs/fuzzing.md
// lists what each input did before its fix.
#include "tests/fuzz/fuzz_input.h"

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <vector>

namespace phantom::fuzz {
namespace {

const std::filesystem::path kRegressions = std::filesystem::path(PHANTOM_SOURCE_DIR) / "tests/fuzz/regressions";

std::string readAll(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct Reader {
    std::function<Refusal(Bytes)> read;
    std::string names;  // what its error must name: the file it read (empty: scene text, whose file is fixed)
};

const std::map<std::string, Reader>& readers() {
    static const std::map<std::string, Reader> all{
        {"scene", {readSceneInput, "apps/phantom-hmd/scenes/fuzz_input.json"}},
        {"mesh_obj", {[](Bytes b) { return readMeshInput(b, ".obj"); }, inputFile(".obj").string()}},
        {"mesh_ply", {[](Bytes b) { return readMeshInput(b, ".ply"); }, inputFile(".ply").string()}},
        {"mesh_gltf", {[](Bytes b) { return readMeshInput(b, ".gltf"); }, inputFile(".gltf").string()}},
        {"bake_file", {readBakeInput, inputFile(".bake").string()}},
        {"probe_exr", {[](Bytes b) { return readProbeInput(b, ".exr"); }, inputFile(".exr").string()}},
        {"probe_hdr", {[](Bytes b) { return readProbeInput(b, ".hdr"); }, inputFile(".hdr").string()}},
        {"probe_pfm", {[](Bytes b) { return readProbeInput(b, ".pfm"); }, inputFile(".pfm").string()}},
        {"calibration", {readCalibrationInput, inputFile(".yml").string()}},
        {"stereo_calibration", {readStereoCalibrationInput, inputFile(".stereo.yml").string()}},
        {"cli", {parseCommandLineInput, ""}},
    };
    return all;
}

TEST(FuzzRegressions, EveryFoundInputIsRefusedWithAClearError) {
    size_t inputs = 0;
    for (const auto& directory : std::filesystem::directory_iterator(kRegressions)) {
        const std::string target = directory.path().filename().string();
        const auto reader = readers().find(target);
        ASSERT_NE(reader, readers().end()) << "no reader for " << directory.path();
        for (const auto& entry : std::filesystem::directory_iterator(directory.path())) {
            if (entry.path().extension() == ".expect") continue;
            SCOPED_TRACE(entry.path().string());
            const std::string bytes = readAll(entry.path());
            const Refusal refusal = reader->second.read(Bytes(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()));
            ASSERT_TRUE(refusal.has_value()) << "accepted";
            EXPECT_NE(refusal->find(reader->second.names), std::string::npos) << *refusal;
            std::filesystem::path expect = entry.path();
            expect += ".expect";
            if (std::filesystem::exists(expect)) {
                std::string problem = readAll(expect);
                while (!problem.empty() && (problem.back() == '\n' || problem.back() == ' ')) problem.pop_back();
                EXPECT_NE(refusal->find(problem), std::string::npos) << *refusal;
            }
            ++inputs;
        }
    }
    EXPECT_GT(inputs, 0u);
}

}  // namespace
}  // namespace phantom::fuzz
