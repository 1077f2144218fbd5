// The bake file: a versioned header, the per-vertex payload, and a checksum over both.
//
//   magic "PHNTBAKE" | u32 version | u32 kind (0 object transfer, 1 receiver) | u32 transfer
//   | u32 order | u32 samples | u32 sampler | u32 bounces | f32 albedo | u64 seed
//   | u64 mesh vertices | u64 first vertex | u64 vertex count | u64 geometry hash of the mesh
//   | u64 geometry hash of the occluder (receivers; 0 otherwise) | u32 shard index | u32 shard count
//   | u32 floats per vertex | payload: vertex count x floats per vertex (f32, little endian)
//   | u64 FNV-1a of everything before it
// Objects store coefficientCount(order) floats per vertex (the transfer); receivers store
// 1 + 2 x that: the shadow ratio under uniform light clamped to [0, 1], then the transfer with
// the occluder and without it (for ratios under any lighting).
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace phantom::bake {

class BakeFileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Version 2 sums the transfer in float blocks (engine/bake/sh_block_sum.h) where version 1 summed a
// double basis per direction: the layout is the same and the values agree to 1e-6, far below the
// sampling noise, so version 1 files are still read; only their bytes differ, so shards of the two
// versions do not merge.
constexpr uint32_t kBakeFileVersion = 2;
constexpr uint32_t kOldestBakeFileVersion = 1;

struct BakeHeader {
    uint32_t version = kBakeFileVersion;
    uint32_t kind = 0;
    uint32_t transfer = 0;
    uint32_t order = 0;
    uint32_t samples = 0;
    uint32_t sampler = 0;
    uint32_t bounces = 0;
    float albedo = 0;
    uint64_t seed = 0;
    uint64_t meshVertices = 0;
    uint64_t firstVertex = 0;
    uint64_t vertexCount = 0;
    uint64_t meshHash = 0;
    uint64_t occluderHash = 0;
    uint32_t shardIndex = 0;
    uint32_t shardCount = 1;
    uint32_t floatsPerVertex = 0;
};

struct BakeFile {
    BakeHeader header;
    std::vector<float> payload;
};

// Written to a temporary name beside `path` and renamed when whole.
void writeBakeFile(const std::filesystem::path& path, const BakeFile& file);
// Throws BakeFileError naming the file: missing, truncated, not a bake file, a version outside
// kOldestBakeFileVersion..kBakeFileVersion, a checksum mismatch.
BakeFile readBakeFile(const std::filesystem::path& path);
// Joins shards of one bake (any order) into the file an unsharded bake writes. Throws
// BakeFileError when they disagree (settings, mesh or file version), overlap or leave a gap.
BakeFile mergeShards(const std::vector<BakeFile>& shards, const std::vector<std::string>& names);

std::string describe(const BakeFile& file);

// Throws BakeFileError when receiver bake `file` was baked under none of `occluders` (its recorded
// occluder hash matches none of their geometry hashes): its shadow ratios are another object's.
void checkOccluder(const BakeFile& file, const std::string& fileName, const std::vector<uint64_t>& occluderHashes,
                   const std::string& occluderNames);

// Throws BakeFileError when `file` was not baked for `mesh` (vertex count or geometry differ).
void checkMatchesMesh(const BakeFile& file, const std::string& fileName, uint64_t meshVertices, uint64_t meshHash,
                      const std::string& meshName);

}  // namespace phantom::bake
