// Merging the shards of a sharded bake (as a scheduler's array job leaves them): a duplicated shard
// and a shard of another mesh, order, seed or sampler are refused with a message naming that shard.
#include "engine/bake/transfer_bake.h"
#include "engine/bake/transfer_file.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>

namespace phantom::bake {
namespace {

BakeFile shard(uint64_t first, uint64_t count, uint64_t total, const std::function<void(BakeHeader&)>& change = {}) {
    BakeFile file;
    file.header.transfer = static_cast<uint32_t>(TransferKind::Shadowed);
    file.header.order = 3;
    file.header.samples = 1024;
    file.header.sampler = static_cast<uint32_t>(Sampler::Stratified);
    file.header.seed = 7;
    file.header.meshVertices = total;
    file.header.firstVertex = first;
    file.header.vertexCount = count;
    file.header.meshHash = 0xb0b;
    file.header.floatsPerVertex = 9;
    if (change) change(file.header);
    file.payload.assign(count * 9, 1.0f);
    return file;
}

std::string mergeError(const std::vector<BakeFile>& shards, const std::vector<std::string>& names) {
    try {
        mergeShards(shards, names);
    } catch (const BakeFileError& error) {
        return error.what();
    }
    return "(merged without error)";
}

TEST(ShardMerge, ADuplicatedShardIsRefusedByName) {
    const std::string error =
        mergeError({shard(0, 4, 12), shard(4, 4, 12), shard(4, 4, 12), shard(8, 4, 12)}, {"s0", "s1", "s1-again", "s2"});
    EXPECT_NE(error.find("overlaps"), std::string::npos) << error;
    EXPECT_TRUE(error.find("'s1'") != std::string::npos || error.find("'s1-again'") != std::string::npos) << error;
}

// Version 1 and 2 bakes differ in the last bits: their shards would not make the bytes of either.
TEST(ShardMerge, AShardOfAnotherFileVersionIsRefusedByName) {
    const std::string error =
        mergeError({shard(0, 4, 12), shard(4, 4, 12, [](BakeHeader& h) { h.version = 1; }), shard(8, 4, 12)}, {"s0", "old", "s2"});
    EXPECT_NE(error.find("shard 'old' has bake file version 1, shard 's0' version 2"), std::string::npos) << error;
    EXPECT_NE(error.find("same build"), std::string::npos) << error;
}

TEST(ShardMerge, AShardOfOtherSettingsIsRefusedByNameAsSuch) {
    const std::vector<std::pair<std::string, std::function<void(BakeHeader&)>>> others{
        {"another-mesh", [](BakeHeader& h) { h.meshHash = 0xcafe; }},
        {"another-order", [](BakeHeader& h) { h.order = 4; }},
        {"another-seed", [](BakeHeader& h) { h.seed = 8; }},
        {"another-sampler", [](BakeHeader& h) { h.sampler = static_cast<uint32_t>(Sampler::Random); }},
    };
    for (const auto& [name, change] : others) {
        const std::string error = mergeError({shard(0, 4, 12), shard(4, 4, 12, change), shard(8, 4, 12)}, {"s0", name, "s2"});
        EXPECT_NE(error.find("'" + name + "'"), std::string::npos) << error;
        EXPECT_NE(error.find("other settings or for another mesh"), std::string::npos) << error;
    }
    // A shard of a mesh with another vertex count also starts elsewhere: still named for its mesh.
    const std::string error = mergeError(
        {shard(0, 4, 12), shard(5, 5, 20, [](BakeHeader& h) { h.meshHash = 0xcafe; }), shard(8, 4, 12)}, {"s0", "teapot", "s2"});
    EXPECT_NE(error.find("'teapot' was baked with other settings or for another mesh"), std::string::npos) << error;
}

}  // namespace
}  // namespace phantom::bake
