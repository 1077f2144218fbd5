// The bake file: round trip, and every way a file can be wrong.
#include "engine/bake/transfer_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace phantom::bake {
namespace {

namespace fs = std::filesystem;

BakeFile sampleFile(uint64_t first, uint64_t count, uint64_t total) {
    BakeFile file;
    file.header.order = 2;
    file.header.samples = 64;
    file.header.meshVertices = total;
    file.header.firstVertex = first;
    file.header.vertexCount = count;
    file.header.meshHash = 0x1234;
    file.header.floatsPerVertex = 4;
    for (uint64_t i = 0; i < count * 4; ++i) file.payload.push_back(static_cast<float>(first * 4 + i) * 0.5f);
    return file;
}

std::string errorOf(const fs::path& path) {
    try {
        readBakeFile(path);
    } catch (const BakeFileError& error) {
        return error.what();
    }
    return "(read without error)";
}

std::vector<char> bytesOf(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeBytes(const fs::path& path, const std::vector<char>& bytes) {
    std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

TEST(BakeFile, RoundTrip) {
    const fs::path path = fs::temp_directory_path() / "phantom-roundtrip.bake";
    const BakeFile file = sampleFile(0, 10, 10);
    writeBakeFile(path, file);
    const BakeFile back = readBakeFile(path);
    EXPECT_EQ(back.payload, file.payload);
    EXPECT_EQ(back.header.meshHash, 0x1234u);
    EXPECT_FALSE(fs::exists(path.string() + ".tmp"));
}

// Version 1 files (double sums) have the same layout and values within 1e-5: still read as they are.
TEST(BakeFile, VersionOneFilesAreStillRead) {
    const fs::path path = fs::temp_directory_path() / "phantom-version1.bake";
    BakeFile file = sampleFile(0, 10, 10);
    file.header.version = 1;
    writeBakeFile(path, file);
    EXPECT_EQ(bytesOf(path)[8], 1);
    const BakeFile back = readBakeFile(path);
    EXPECT_EQ(back.header.version, 1u);
    EXPECT_EQ(back.payload, file.payload);
    EXPECT_EQ(BakeHeader{}.version, 2u);
}

TEST(BakeFile, TruncatedCorruptedWrongVersionAndForeignFilesAreRejected) {
    const fs::path good = fs::temp_directory_path() / "phantom-good.bake";
    writeBakeFile(good, sampleFile(0, 10, 10));
    const std::vector<char> bytes = bytesOf(good);

    const fs::path truncated = fs::temp_directory_path() / "phantom-truncated.bake";
    writeBytes(truncated, std::vector<char>(bytes.begin(), bytes.begin() + 100));
    EXPECT_NE(errorOf(truncated).find("truncated"), std::string::npos) << errorOf(truncated);
    EXPECT_NE(errorOf(truncated).find("phantom-truncated.bake"), std::string::npos);

    std::vector<char> flipped = bytes;
    flipped[bytes.size() - 20] ^= 0x40;
    const fs::path corrupted = fs::temp_directory_path() / "phantom-corrupted.bake";
    writeBytes(corrupted, flipped);
    EXPECT_NE(errorOf(corrupted).find("checksum mismatch"), std::string::npos) << errorOf(corrupted);

    std::vector<char> future = bytes;
    future[8] = 9;  // the version, right after the magic
    const fs::path versioned = fs::temp_directory_path() / "phantom-version.bake";
    writeBytes(versioned, future);
    EXPECT_NE(errorOf(versioned).find("has version 9, this build reads versions 1 to 2"), std::string::npos) << errorOf(versioned);

    const fs::path foreign = fs::temp_directory_path() / "phantom-foreign.bake";
    writeBytes(foreign, std::vector<char>(200, 'x'));
    EXPECT_NE(errorOf(foreign).find("is not a phantom bake file"), std::string::npos);
    EXPECT_NE(errorOf("/nonexistent.bake").find("cannot open"), std::string::npos);
}

TEST(BakeFile, AFileForAnotherMeshIsRejected) {
    const BakeFile file = sampleFile(0, 10, 10);
    EXPECT_NO_THROW(checkMatchesMesh(file, "a.bake", 10, 0x1234, "bunny.obj"));
    try {
        checkMatchesMesh(file, "a.bake", 11, 0x1234, "bunny.obj");
        FAIL();
    } catch (const BakeFileError& error) {
        EXPECT_STREQ(error.what(), "bake file 'a.bake' is for a mesh of 10 vertices, but 'bunny.obj' has 11");
    }
    EXPECT_THROW(checkMatchesMesh(file, "a.bake", 10, 0x9999, "bunny.obj"), BakeFileError);
}

TEST(BakeFile, ShardsMergeIntoTheUnshardedFileAndGapsAreRefused) {
    const BakeFile whole = sampleFile(0, 10, 10);
    const BakeFile merged = mergeShards({sampleFile(7, 3, 10), sampleFile(0, 3, 10), sampleFile(3, 4, 10)}, {"c", "a", "b"});
    EXPECT_EQ(merged.payload, whole.payload);
    const fs::path a = fs::temp_directory_path() / "phantom-whole.bake", b = fs::temp_directory_path() / "phantom-merged.bake";
    writeBakeFile(a, whole);
    writeBakeFile(b, merged);
    EXPECT_EQ(bytesOf(a), bytesOf(b));
    EXPECT_THROW(mergeShards({sampleFile(0, 3, 10), sampleFile(4, 6, 10)}, {"a", "b"}), BakeFileError);
    BakeFile other = sampleFile(3, 7, 10);
    other.header.samples = 128;
    EXPECT_THROW(mergeShards({sampleFile(0, 3, 10), other}, {"a", "b"}), BakeFileError);
}

}  // namespace
}  // namespace phantom::bake
