// `phantom-bake MESH --out FILE`: per-vertex SH transfer, or with --receiver the shadow ratios of
// a receiver under MESH; `merge` joins shards, `info` describes a bake file.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace phantom::apps {

// More threads than this only add overhead on any machine the bake runs on; an unbounded count
// exhausts the process's threads and aborts.
constexpr unsigned kMaxBakeThreads = 256;

struct BakeCommandOptions {
    std::string mesh;
    std::string out;
    std::string transfer = "shadowed";
    std::string sampler = "stratified";
    std::string receiver;
    std::string shard;  // "I/N", I counted from 0
    int order = 3;
    uint32_t samples = 256;
    uint64_t seed = 1;
    unsigned threads = 0;
    uint32_t bounces = 1;
    float albedo = 0.7f;
    bool quiet = false;  // no progress line
};

struct MergeCommandOptions {
    std::vector<std::string> shards;
    std::string out;
};

void addBakeOptions(CLI::App& app, BakeCommandOptions& options);
int runBake(const BakeCommandOptions& options);

CLI::App* addMergeCommand(CLI::App& app, MergeCommandOptions& options);
int runMerge(const MergeCommandOptions& options);

CLI::App* addInfoCommand(CLI::App& app, std::string& file);
int runInfo(const std::string& file);

}  // namespace phantom::apps
