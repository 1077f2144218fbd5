#include "apps/phantom-bake/bake_command.h"

#include "apps/common/cli_options.h"
#include "apps/common/progress.h"

#include "engine/bake/transfer_bake.h"
#include "engine/bake/transfer_file.h"
#include "engine/sh/conventions.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <future>
#include <regex>
#include <thread>

namespace phantom::apps {
namespace {

struct ShardRange {
    uint32_t index = 0, count = 1;
    size_t first = 0, vertices = 0;
};

// A shard of no vertex is refused: its file would merge to nothing and hide a wrong N.
ShardRange shardRange(const std::string& text, size_t vertices, const std::string& meshName) {
    ShardRange range;
    range.vertices = vertices;
    if (text.empty()) return range;
    std::smatch match;
    std::regex_match(text, match, std::regex(R"((\d+)/(\d+))"));  // checked by the parser
    range.index = static_cast<uint32_t>(std::stoul(match[1]));
    range.count = static_cast<uint32_t>(std::stoul(match[2]));
    if (range.count > vertices) {
        throw CLI::ValidationError("--shard", text + ": '" + meshName + "' has " + std::to_string(vertices) +
                                                  " vertices, so N must be at most " + std::to_string(vertices) +
                                                  " (every shard needs a vertex)");
    }
    range.first = vertices * range.index / range.count;
    range.vertices = vertices * (range.index + 1) / range.count - range.first;
    return range;
}

// The progress line (apps/common/progress.h): vertices done, rays per second, time left; runs
// `work` meanwhile.
template <typename Work>
auto withProgress(const bake::BakeProgress& progress, size_t total, bool quiet, Work&& work) {
    auto future = std::async(std::launch::async, std::forward<Work>(work));
    ProgressLine line(quiet);
    do {
        if (!line.due()) continue;
        const double seconds = line.elapsed();
        const size_t done = progress.verticesDone.load();
        const double left = done > 0 ? seconds * static_cast<double>(total - std::min(done, total)) / static_cast<double>(done) : -1.0;
        char text[128];
        std::snprintf(text, sizeof text, "vertices %zu/%zu (%.1f%%)  %.3g Mrays/s  %s left", done, total,
                      total ? 100.0 * static_cast<double>(done) / static_cast<double>(total) : 100.0,
                      static_cast<double>(progress.rays.load()) / std::max(seconds, 1e-9) / 1e6, formatSeconds(left).c_str());
        line.show(text);
    } while (future.wait_for(std::chrono::milliseconds(200)) != std::future_status::ready);
    line.clear();
    return future.get();
}

void reportMesh(const scene::Mesh& mesh, const scene::MeshReport& report) {
    std::printf("mesh %s: %zu vertices, %zu triangles", mesh.source.c_str(), mesh.positions.size(), mesh.triangleCount());
    if (report.degenerateTriangles) std::printf(", %zu degenerate triangles (cast nothing)", report.degenerateTriangles);
    if (report.zeroNormals) std::printf(", %zu vertices without a normal (transfer 0)", report.zeroNormals);
    std::printf("\n");
}

}  // namespace

void addBakeOptions(CLI::App& app, BakeCommandOptions& options) {
    app.add_option("MESH", options.mesh, "the virtual object (OBJ, PLY, glTF, ...)");
    app.add_option("--out", options.out, "the bake file to write");
    app.add_option("--transfer", options.transfer, "unshadowed, shadowed or interreflected")
        ->check(CLI::IsMember({"unshadowed", "shadowed", "interreflected"}));
    app.add_option("--bounces", options.bounces, "diffuse bounces (interreflected)")->check(CLI::Range(1u, 16u));
    app.add_option("--albedo", options.albedo, "diffuse albedo of the bounces (interreflected)")->check(numberIn(0.0, 1.0));
    app.add_option("--order", options.order, "SH bands (1..16)")->check(CLI::Range(1, 16));
    app.add_option("--samples", options.samples, "directions per vertex")->check(CLI::Range(1u, 1u << 24));
    app.add_option("--sampler", options.sampler, "stratified (jittered grid) or random")
        ->check(CLI::IsMember({"stratified", "random"}));
    app.add_option("--seed", options.seed, "random seed: the same seed gives the same file");
    app.add_option("--threads", options.threads,
                   "worker threads, at most " + std::to_string(kMaxBakeThreads) + " (0: all cores); the result does not depend on it")
        ->check(CLI::Range(0u, kMaxBakeThreads));
    app.add_flag("--quiet", options.quiet, "no progress line on stderr (it is shown only when stderr is a terminal)");
    app.add_option("--receiver", options.receiver, "bake the shadow ratios of this receiver mesh under MESH instead");
    app.add_option("--shard", options.shard, "bake only shard I of N (I counted from 0); join with `merge`")
        ->check(CLI::Validator(
            [](std::string& text) {
                std::smatch m;
                if (!std::regex_match(text, m, std::regex(R"((\d+)/(\d+))"))) return std::string("expected I/N");
                if (m[1].length() > 9 || m[2].length() > 9) return std::string("I and N must be below 10^9");
                return std::stoul(m[1]) < std::stoul(m[2]) ? std::string() : std::string("I must be below N");
            },
            "I/N"));
}

int runBake(const BakeCommandOptions& options) {
    if (options.mesh.empty() || options.out.empty()) {
        throw CLI::RequiredError("phantom-bake MESH --out FILE (or a command: probe, merge, info)");
    }
    checkOutputFile("--out", options.out);
    bake::BakeOptions bakeOptions;
    bakeOptions.transfer = bake::parseTransferKind(options.transfer);
    bakeOptions.order = options.order;
    bakeOptions.samples = options.samples;
    bakeOptions.sampler = bake::parseSampler(options.sampler);
    bakeOptions.seed = options.seed;
    bakeOptions.threads = options.threads;
    bakeOptions.bounces = bakeOptions.transfer == bake::TransferKind::Interreflected ? options.bounces : 0;
    bakeOptions.albedo = bakeOptions.transfer == bake::TransferKind::Interreflected ? options.albedo : 0.0f;

    scene::MeshReport report;
    const scene::Mesh object = scene::loadMesh(options.mesh, &report);
    reportMesh(object, report);
    const size_t coefficients = sh::coefficientCount(options.order);

    bake::BakeFile file;
    bake::BakeHeader& h = file.header;
    h.transfer = static_cast<uint32_t>(bakeOptions.transfer);
    h.order = static_cast<uint32_t>(options.order);
    h.samples = options.samples;
    h.sampler = static_cast<uint32_t>(bakeOptions.sampler);
    h.bounces = bakeOptions.bounces;
    h.albedo = bakeOptions.albedo;
    h.seed = options.seed;
    bake::BakeProgress progress;
    const auto start = std::chrono::steady_clock::now();
    if (options.receiver.empty()) {
        const ShardRange range = shardRange(options.shard, object.positions.size(), options.mesh);
        h.kind = 0;
        h.meshVertices = object.positions.size();
        h.meshHash = scene::geometryHash(object);
        h.floatsPerVertex = static_cast<uint32_t>(coefficients);
        h.firstVertex = range.first;
        h.vertexCount = range.vertices;
        h.shardIndex = range.index;
        h.shardCount = range.count;
        file.payload = withProgress(progress, range.vertices, options.quiet, [&] {
            return bake::bakeTransfer(object, {&object}, bakeOptions, range.first, range.vertices, &progress);
        });
    } else {
        scene::MeshReport receiverReport;
        const scene::Mesh receiver = scene::loadMesh(options.receiver, &receiverReport);
        reportMesh(receiver, receiverReport);
        const ShardRange range = shardRange(options.shard, receiver.positions.size(), options.receiver);
        bakeOptions.transfer = bake::TransferKind::Shadowed;
        h.transfer = static_cast<uint32_t>(bake::TransferKind::Shadowed);
        h.bounces = 0;
        h.albedo = 0;
        h.kind = 1;
        h.meshVertices = receiver.positions.size();
        h.meshHash = scene::geometryHash(receiver);
        h.occluderHash = scene::geometryHash(object);
        h.floatsPerVertex = static_cast<uint32_t>(1 + 2 * coefficients);
        h.firstVertex = range.first;
        h.vertexCount = range.vertices;
        h.shardIndex = range.index;
        h.shardCount = range.count;
        const auto [with, without] = withProgress(progress, 2 * range.vertices, options.quiet, [&] {
            return std::pair{bake::bakeTransfer(receiver, {&object}, bakeOptions, range.first, range.vertices, &progress),
                             bake::bakeTransfer(receiver, {}, bakeOptions, range.first, range.vertices, &progress)};
        });
        file.payload.reserve(range.vertices * h.floatsPerVertex);
        for (size_t v = 0; v < range.vertices; ++v) {
            const float shadowed = with[v * coefficients], open = without[v * coefficients];
            file.payload.push_back(open > 0 ? std::clamp(shadowed / open, 0.0f, 1.0f) : 1.0f);
            file.payload.insert(file.payload.end(), with.begin() + static_cast<std::ptrdiff_t>(v * coefficients),
                                with.begin() + static_cast<std::ptrdiff_t>((v + 1) * coefficients));
            file.payload.insert(file.payload.end(), without.begin() + static_cast<std::ptrdiff_t>(v * coefficients),
                                without.begin() + static_cast<std::ptrdiff_t>((v + 1) * coefficients));
        }
    }
    bake::writeBakeFile(options.out, file);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("wrote %s: %llu vertices x %u floats, %.3g Mrays in %.2f s (%.3g Mrays/s)\n", options.out.c_str(),
                static_cast<unsigned long long>(h.vertexCount), h.floatsPerVertex, static_cast<double>(progress.rays.load()) / 1e6,
                seconds, static_cast<double>(progress.rays.load()) / std::max(seconds, 1e-9) / 1e6);
    return 0;
}

CLI::App* addMergeCommand(CLI::App& app, MergeCommandOptions& options) {
    CLI::App* merge = app.add_subcommand("merge", "join the shards of one bake into the file an unsharded bake writes");
    merge->add_option("SHARDS", options.shards, "the shard files, in any order")->required();
    merge->add_option("--out", options.out, "the merged file")->required();
    return merge;
}

int runMerge(const MergeCommandOptions& options) {
    checkOutputFile("--out", options.out);
    std::vector<bake::BakeFile> shards;
    for (const std::string& name : options.shards) shards.push_back(bake::readBakeFile(name));
    bake::writeBakeFile(options.out, bake::mergeShards(shards, options.shards));
    std::printf("wrote %s from %zu shards\n", options.out.c_str(), shards.size());
    return 0;
}

CLI::App* addInfoCommand(CLI::App& app, std::string& file) {
    CLI::App* info = app.add_subcommand("info", "describe a bake file");
    info->add_option("FILE", file, "the bake file")->required();
    return info;
}

int runInfo(const std::string& file) {
    std::printf("%s: %s", file.c_str(), bake::describe(bake::readBakeFile(file)).c_str());
    return 0;
}

}  // namespace phantom::apps
