// A scene too large for the device, with a real limit: a phantom of 390k triangles whose worst-case
// shadow volume (every triangle capped, every edge extruded: 24 vertices of 16 bytes a triangle) is
// past lavapipe's maxStorageBufferRange of 128 MiB. Until this refusal, the volume buffer was cut
// to the limit and geometry past it silently dropped. It must be refused at load, before any
// frame, naming the phantom, the buffer, its size and the limit; no output is written.
#include "tests/apps/run_program.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using phantom::testing::freshDirectory;
using phantom::testing::runProgramSplit;
using phantom::testing::SplitRun;

// A flat n x n grid of quads, two triangles each, 0.2 m across.
void writeGrid(const fs::path& path, int n) {
    std::ofstream out(path);
    for (int y = 0; y <= n; ++y) {
        for (int x = 0; x <= n; ++x) out << "v " << 0.2 * x / n - 0.1 << " " << 0.2 * y / n - 0.1 << " 0\n";
    }
    auto index = [n](int x, int y) { return y * (n + 1) + x + 1; };
    for (int y = 0; y < n; ++y) {
        for (int x = 0; x < n; ++x) {
            out << "f " << index(x, y) << " " << index(x + 1, y) << " " << index(x + 1, y + 1) << "\n";
            out << "f " << index(x, y) << " " << index(x + 1, y + 1) << " " << index(x, y + 1) << "\n";
        }
    }
}

json litScene(const std::string& mesh) {
    return {{"version", 1},
            {"input", "demo"},
            {"camera", {{"calibration", "demo"}}},
            {"markers", {{"family", "tag36h11"}, {"tags", {{{"id", 0}, {"size", 0.16}}}}}},
            {"phantoms", {{{"name", "slab"}, {"mesh", mesh}, {"marker", 0}}}},
            {"lights", {{{"name", "lamp"}, {"type", "point"}, {"intensity", 0.1}, {"range", 2.0}, {"position", {0.0, 0.0, 0.5}}}}},
            {"shadows", {{"phantoms_cast", true}}}};
}

TEST(PhantomHmdSceneSize, AShadowVolumePastMaxStorageBufferRangeIsRefusedAtLoad) {
    const fs::path dir = freshDirectory("fault-scene-size");
    constexpr int kQuads = 442;  // 390,728 triangles: a worst case of 150 MB (143 MiB) against 128 MiB
    writeGrid(dir / "slab.obj", kQuads);
    std::ofstream(dir / "scene.json") << litScene("slab.obj").dump(2);
    const SplitRun run = runProgramSplit(PHANTOM_HMD_PATH, "--device llvmpipe --scene scene.json --frames 2 --stats stats.json --out out", dir, 120);
    EXPECT_EQ(run.exitCode, 1) << run.out << run.err;
    // 6 vertices a triangle for its caps and 6 a face of each edge (3 a triangle): 24 x 2n^2 x 16 bytes.
    const uint64_t worstCase = uint64_t{24} * 2 * kQuads * kQuads * 16;
    EXPECT_NE(run.err.find("the scene is too large for the device: the shadow volume of phantom 'slab'"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("is " + std::to_string(worstCase) + " bytes"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("maxStorageBufferRange of 134217728 bytes"), std::string::npos) << run.err;
    EXPECT_EQ(run.out.find("frames "), std::string::npos) << "refused before the first frame: " << run.out;
    EXPECT_FALSE(fs::exists(dir / "stats.json"));
    EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(PhantomHmdSceneSize, TheSameSceneWithASmallerSlabRuns) {
    const fs::path dir = freshDirectory("fault-scene-size-fits");
    writeGrid(dir / "slab.obj", 40);
    std::ofstream(dir / "scene.json") << litScene("slab.obj").dump(2);
    const SplitRun run = runProgramSplit(PHANTOM_HMD_PATH, "--device llvmpipe --scene scene.json --frames 2 --out out", dir, 120);
    EXPECT_EQ(run.exitCode, 0) << run.out << run.err;
    EXPECT_EQ(run.err.find("too large"), std::string::npos) << run.err;
}

}  // namespace
