// The bad inputs of issue 14's table, each given to the real program as a user would: every one
// must exit 1 (runtime) or 2 (usage) within the time limit, name the input and the problem on
// stderr, and leave no output file behind. The inputs are made here from tests/data (truncated,
// edited) so no damaged file is kept in the repository.
#include "tests/apps/run_program.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <fstream>
#include <functional>
#include <initializer_list>
#include <set>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using phantom::testing::freshDirectory;
using phantom::testing::runProgramSplit;
using phantom::testing::SplitRun;

const fs::path kData = PHANTOM_TEST_DATA;
const fs::path kScenes = PHANTOM_SCENES_DIR;

std::set<std::string> filesIn(const fs::path& dir) {
    std::set<std::string> names;
    for (const auto& entry : fs::recursive_directory_iterator(dir)) names.insert(fs::relative(entry.path(), dir).string());
    return names;
}

// Runs `program arguments` in `dir` and checks the refusal: the exit code, every fragment on
// stderr, and that the run added no file to `dir`.
void expectRefused(const std::string& program, const std::string& arguments, const fs::path& dir, int exitCode,
                   std::initializer_list<std::string> fragments) {
    const std::set<std::string> before = filesIn(dir);
    const SplitRun run = runProgramSplit(program, arguments, dir);
    EXPECT_EQ(run.exitCode, exitCode) << arguments << "\nstdout: " << run.out << "\nstderr: " << run.err;
    for (const std::string& fragment : fragments) {
        EXPECT_NE(run.err.find(fragment), std::string::npos) << arguments << ": '" << fragment << "' not on stderr: " << run.err;
    }
    EXPECT_EQ(filesIn(dir), before) << arguments << ": the failed run left a file";
}

void writeText(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

void writePrefix(const fs::path& from, const fs::path& to, size_t bytes) {
    std::ifstream in(from, std::ios::binary);
    std::string data(bytes, '\0');
    in.read(data.data(), static_cast<std::streamsize>(bytes));
    data.resize(static_cast<size_t>(in.gcount()));
    writeText(to, data);
}

void writeGray(const fs::path& path, int width, int height) {
    cv::imwrite(path.string(), cv::Mat(height, width, CV_8UC1, cv::Scalar(128)));
}

// A scene with one marker and the table phantom, edited by `edit`; its files copied beside it.
fs::path sceneWith(const fs::path& dir, const std::function<void(json&)>& edit = {}) {
    fs::copy_file(kScenes / "table.obj", dir / "table.obj", fs::copy_options::overwrite_existing);
    json scene = {{"version", 1},
                  {"input", "demo"},
                  {"camera", {{"calibration", "demo"}}},
                  {"markers", {{"tags", json::array({{{"id", 0}, {"size", 0.16}}})}}},
                  {"phantoms", json::array({{{"name", "table"}, {"mesh", "table.obj"}, {"marker", 0}}})}};
    if (edit) edit(scene);
    writeText(dir / "scene.json", scene.dump(2));
    return dir / "scene.json";
}

const std::string kCamera = " --fx 300 --fy 300 --cx 4 --cy 4 --tag-size 0.1";

// Row 1: apriltag's quad threshold read outside its tiles on images smaller than one tile.
TEST(BadInput, TinyImagesAreRefusedBeforeTagDetection) {
    const auto dir = freshDirectory("bad-tiny-image");
    for (auto [w, h] : {std::pair{1, 1}, {2, 2}, {3, 3}, {4, 4}, {640, 1}, {7, 8}}) {
        const std::string name = std::to_string(w) + "x" + std::to_string(h) + ".png";
        writeGray(dir / name, w, h);
        expectRefused(PHANTOM_TRACE_PATH, "detect --image " + name + kCamera, dir, 1,
                      {"image '" + name + "' is " + std::to_string(w) + "x" + std::to_string(h), "at least 8x8 pixels"});
    }
    // At the bound the image is legal: nothing to find, said by name.
    writeGray(dir / "8x8.png", 8, 8);
    expectRefused(PHANTOM_TRACE_PATH, "detect --image 8x8.png" + kCamera, dir, 1, {"no tag36h11 marker found in '8x8.png'"});
    expectRefused(PHANTOM_TRACE_PATH, "detect --image 8x8.png --decimate 4" + kCamera, dir, 1, {"at least 16x16 pixels"});
}

// Row 2: the frame-size check now runs before tracking.
TEST(BadInput, ATinyInputFrameIsRefusedBeforeTracking) {
    const auto dir = freshDirectory("bad-tiny-input");
    sceneWith(dir);
    writeGray(dir / "one.png", 1, 1);
    expectRefused(PHANTOM_HMD_PATH, "--scene scene.json --input one.png --frames 1 --out out", dir, 1,
                  {"input 'one.png' is 1x1", "at least 8x8 pixels"});
}

// Row 3: an index past the vertices, refused by the importer's validation instead of crashing it.
TEST(BadInput, APlyFaceIndexPastTheVerticesIsRefused) {
    const auto dir = freshDirectory("bad-ply-index");
    writeText(dir / "bad.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                               "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                               "0 0 0\n1 0 0\n0 1 0\n3 0 1 77777\n");
    expectRefused(PHANTOM_BAKE_PATH, "bad.ply --out x.bake --samples 4", dir, 1, {"cannot load mesh 'bad.ply'", "out of range"});
    sceneWith(dir, [](json& s) { s["phantoms"][0]["mesh"] = "bad.ply"; });
    expectRefused(PHANTOM_HMD_PATH, "--scene scene.json --frames 1 --out out", dir, 1,
                  {"scene.json: phantoms[0].mesh", "bad.ply'", "out of range"});
}

// Row 4: a truncated PLY, refused by its header's counts or by the importer's validation.
TEST(BadInput, ATruncatedPlyIsRefused) {
    const auto dir = freshDirectory("bad-ply-truncated");
    const fs::path bunny = kData / "meshes" / "stanford_bun_zipper_res4.ply";
    writePrefix(bunny, dir / "head.ply", 600);
    expectRefused(PHANTOM_BAKE_PATH, "head.ply --out x.bake --samples 4", dir, 1,
                  {"mesh 'head.ply'", "declares 453 vertex entries", "truncated"});
    // Cut inside the faces, where the counts still fit the bytes that are left.
    writePrefix(bunny, dir / "tail.ply", fs::file_size(bunny) - 40);
    expectRefused(PHANTOM_BAKE_PATH, "tail.ply --out x.bake --samples 4", dir, 1,
                  {"mesh 'tail.ply' ends inside face", "of 948 (truncated)"});
}

// Row 5: the thread count has an upper bound.
TEST(BadInput, TooManyBakeThreadsAreAUsageError) {
    const auto dir = freshDirectory("bad-threads");
    expectRefused(PHANTOM_BAKE_PATH, "'" + (kData / "meshes" / "probulator_bunny.obj").string() + "' --out x.bake --threads 100000",
                  dir, 2, {"phantom-bake: --threads", "100000 not in range 0 to 256"});
}

// Row 6: a scene's lights are bounded by what one frame can draw on the device.
TEST(BadInput, TooManyLightsAreRefusedAtLoad) {
    const auto dir = freshDirectory("bad-lights");
    sceneWith(dir, [](json& s) {
        json lights = json::array();
        for (int i = 0; i < 10000; ++i) {
            lights.push_back({{"name", "l" + std::to_string(i)}, {"type", "point"}, {"position", {0, 0, 1}}});
        }
        s["lights"] = lights;
    });
    expectRefused(PHANTOM_HMD_PATH, "--scene scene.json --frames 1 --out out", dir, 1,
                  {"scene.json: lights", "10000 lights", "at most 128"});
    sceneWith(dir, [](json& s) {
        s["fire"] = json::array({{{"name", "f"}, {"particles", 100000}, {"groups", 4096}}});
    });
    expectRefused(PHANTOM_HMD_PATH, "--scene scene.json --frames 1 --out out", dir, 1,
                  {"scene.json: fire[0].groups", "must be in [1, 128], is 4096"});
}

// Row 7, and a demo input of the same kind: refused before anything is allocated.
TEST(BadInput, AFrameTooLargeForTheDeviceIsRefused) {
    const auto dir = freshDirectory("bad-size");
    expectRefused(PHANTOM_HMD_PATH, "--frames 1 --size 16384x16384 --out out", dir, 1,
                  {"--size 16384x16384", "268435456 pixels", "16777216 (4096x4096)"});
    sceneWith(dir);
    expectRefused(PHANTOM_HMD_PATH, "--scene scene.json --input demo:100000x100000 --frames 1 --out out", dir, 1,
                  {"input 'demo:100000x100000'", "10000000000 pixels", "16777216"});
}

// Row 8: a truncated Radiance file would hang stb's decoder.
TEST(BadInput, ATruncatedHdrProbeIsRefused) {
    const auto dir = freshDirectory("bad-hdr");
    writePrefix(kData / "hdr" / "probulator_uffizi.hdr", dir / "cut.hdr", 35934);
    expectRefused(PHANTOM_BAKE_PATH, "probe cut.hdr", dir, 1, {"probe 'cut.hdr' is truncated", "scanline"});
    sceneWith(dir, [](json& s) { s["probe"] = {{"file", "cut.hdr"}}; });
    expectRefused(PHANTOM_HMD_PATH, "--scene scene.json --frames 1 --out out", dir, 1,
                  {"scene.json: probe.file", "probe 'cut.hdr' is truncated"});
}

// Row 9: a PLY header's count against the file's length.
TEST(BadInput, APlyCountPastTheFilesLengthIsRefused) {
    const auto dir = freshDirectory("bad-ply-count");
    writeText(dir / "many.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                                "element face 999999999\nproperty list uchar int vertex_indices\nend_header\n"
                                "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    expectRefused(PHANTOM_BAKE_PATH, "many.ply --out x.bake", dir, 1,
                  {"mesh 'many.ply'", "declares 999999999 face entries", "bytes follow the header"});
    writeText(dir / "huge.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 99999999999\nproperty float x\nend_header\n");
    expectRefused(PHANTOM_BAKE_PATH, "huge.ply --out x.bake", dir, 1, {"mesh 'huge.ply'", "2147483647"});
}

// Row 10: subdivision is bounded by the triangles it makes.
TEST(BadInput, ATinySubdivisionIsRefused) {
    const auto dir = freshDirectory("bad-subdivide");
    const std::string duck = "'" + (kData / "apriltag" / "duckietown" / "test_image_multiple_01.png").string() + "'";
    expectRefused(PHANTOM_TRACE_PATH,
                  "phantom --image " + duck + " --fx 338.5633 --fy 338.9393 --cx 336.4550 --cy 230.4870 --tag-size 0.065 "
                  "--decimate 1 --polygon '100,100 200,100 200,200' --subdivide 0.0000001 --out p.obj",
                  dir, 1, {"subdividing to edges of 1e-07 m", "more than 1048576 triangles", "smallest edge"});
}

// Row 11: NaN passes CLI11's ranges; numberIn refuses it.
TEST(BadInput, NaNOptionsAreUsageErrors) {
    const auto dir = freshDirectory("bad-nan");
    const std::string bunny = "'" + (kData / "meshes" / "probulator_bunny.obj").string() + "'";
    expectRefused(PHANTOM_BAKE_PATH, bunny + " --out x.bake --transfer interreflected --albedo nan", dir, 2,
                  {"phantom-bake: --albedo: nan is not in [0, 1]"});
    const std::string probe = "'" + (kData / "hdr" / "probulator_uffizi.hdr").string() + "'";
    expectRefused(PHANTOM_BAKE_PATH, "probe " + probe + " --sun-threshold nan", dir, 2, {"--sun-threshold: nan is not in [0, 1e+06]"});
}

// Row 12: a receiver bake records its occluder's geometry hash; the scene's objects must match it.
TEST(BadInput, AReceiverBakeOfAnotherOccluderIsRefused) {
    const auto dir = freshDirectory("bad-occluder");
    for (const char* mesh : {"utah_teapot.obj", "probulator_bunny.obj"}) {
        fs::copy_file(kData / "meshes" / mesh, dir / mesh, fs::copy_options::overwrite_existing);
    }
    fs::copy_file(kData / "hdr" / "probulator_uffizi.hdr", dir / "probe.hdr", fs::copy_options::overwrite_existing);
    sceneWith(dir, [](json& s) {
        s["probe"] = {{"file", "probe.hdr"}};
        s["objects"] = json::array({{{"name", "bunny"}, {"mesh", "probulator_bunny.obj"}, {"marker", 0}}});
        s["receivers"] = json::array({{{"phantom", "table"}, {"bake", "table.bake"}}});
    });
    ASSERT_EQ(runProgramSplit(PHANTOM_BAKE_PATH, "utah_teapot.obj --receiver table.obj --order 2 --samples 4 --out table.bake", dir)
                  .exitCode,
              0);
    expectRefused(PHANTOM_HMD_PATH, "--scene scene.json --frames 1 --out out", dir, 1,
                  {"scene.json: receivers[0].bake", "receiver bake 'table.bake'",
                   "none of the scene's objects (bunny)"});
}

// Row 13: values past their bounds, a key given twice, no frame, a shard of no vertex.
TEST(BadInput, AbsurdValuesAndDuplicatedKeysAreRefused) {
    const auto dir = freshDirectory("bad-values");
    const std::string run = "--scene scene.json --frames 1 --out out";
    sceneWith(dir, [](json& s) { s["markers"]["tags"][0]["size"] = 1e308; });
    expectRefused(PHANTOM_HMD_PATH, run, dir, 1, {"scene.json: markers.tags[0].size: must be at most 10, is 1e+308"});
    sceneWith(dir, [](json& s) { s["camera"]["near"] = 1e308; });
    expectRefused(PHANTOM_HMD_PATH, run, dir, 1, {"scene.json: camera.near: must be at most 10, is 1e+308"});
    sceneWith(dir, [](json& s) { s["phantoms"][0]["position"] = {0, 1e308, 0}; });
    expectRefused(PHANTOM_HMD_PATH, run, dir, 1, {"scene.json: phantoms[0].position[1]: must be within +-10000, is 1e+308"});
    fs::copy_file(kData / "hdr" / "probulator_uffizi.hdr", dir / "probe.hdr", fs::copy_options::overwrite_existing);
    sceneWith(dir, [](json& s) { s["probe"] = {{"file", "probe.hdr"}, {"intensity", 1e308}}; });
    expectRefused(PHANTOM_HMD_PATH, run, dir, 1, {"scene.json: probe.intensity: must be at most 1e+06, is 1e+308"});
    writeText(dir / "scene.json", R"({"version": 1, "input": "demo", "input": "cam:0"})");
    expectRefused(PHANTOM_HMD_PATH, run, dir, 1, {"scene.json: input: the key 'input' is given twice in this object"});
    expectRefused(PHANTOM_TRACE_PATH, "detect --image x.png --tag-size 1e308 --fx 1 --fy 1", dir, 2,
                  {"phantom-trace: --tag-size: 1e308 is not in (0, 10]"});
    expectRefused(PHANTOM_HMD_PATH, "--frames 0", dir, 2, {"phantom-hmd: --frames", "0 not in range 1 to 100000000"});
    fs::copy_file(kScenes / "table.obj", dir / "table.obj", fs::copy_options::overwrite_existing);
    expectRefused(PHANTOM_BAKE_PATH, "table.obj --out s.bake --shard 1/99999", dir, 2,
                  {"--shard", "'table.obj' has", "N must be at most"});
}

// The messages that did not name the input or stated the wrong problem.
TEST(BadInput, MessagesNameTheInputAndTheProblem) {
    const auto dir = freshDirectory("bad-messages");
    sceneWith(dir);
    std::string text;
    {
        std::ifstream in(dir / "scene.json");
        text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    const std::string marker = "\"size\": 0.16";
    text.replace(text.find(marker), marker.size(), "\"size\": 1e999");
    writeText(dir / "scene.json", text);
    expectRefused(PHANTOM_HMD_PATH, "--scene scene.json --frames 1 --out out", dir, 1,
                  {"scene.json: markers.tags[0].size: a number too large for a double"});

    fs::create_directories(dir / "folder");
    const std::string bunny = "'" + (kData / "meshes" / "probulator_bunny.obj").string() + "'";
    expectRefused(PHANTOM_BAKE_PATH, bunny + " --out folder", dir, 2, {"--out: 'folder' is a directory"});
    expectRefused(PHANTOM_BAKE_PATH, "folder --out x.bake", dir, 1, {"mesh 'folder' is a directory"});
    expectRefused(PHANTOM_BAKE_PATH, "probe folder", dir, 1, {"probe 'folder' is a directory"});
    expectRefused(PHANTOM_BAKE_PATH, "info folder", dir, 1, {"bake file 'folder' is a directory"});
    expectRefused(PHANTOM_HMD_PATH, "--scene folder", dir, 1, {"folder: is a directory, not a scene file"});
    expectRefused(PHANTOM_HMD_PATH, "--frames 1 --stats folder", dir, 2, {"--stats: 'folder' is a directory"});

    // Range errors: the whole program name, and bounds in a few digits.
    const SplitRun pace = runProgramSplit(PHANTOM_HMD_PATH, "--scene scene.json --pace -1", dir);
    EXPECT_EQ(pace.exitCode, 2);
    EXPECT_EQ(pace.err.rfind("phantom-hmd: --pace: -1 is not in (0, 1000]", 0), 0u) << pace.err;
    const SplitRun tag = runProgramSplit(PHANTOM_TRACE_PATH, "detect --image x.png --tag-size -1 --fx 1 --fy 1", dir);
    EXPECT_EQ(tag.exitCode, 2);
    EXPECT_EQ(tag.err.rfind("phantom-trace: --tag-size: -1 is not in (0, 10]", 0), 0u) << tag.err;
    EXPECT_LT(tag.err.size(), 200u) << tag.err;

    expectRefused(PHANTOM_CONFORMANCE_PATH, "--device 99", dir, 1, {"phantom-conformance: ", "'99' matches no Vulkan device"});
    expectRefused(PHANTOM_CONFORMANCE_PATH, "--case NOMATCH", dir, 2, {"--case: 'NOMATCH' matches none of the cases"});
}

}  // namespace
