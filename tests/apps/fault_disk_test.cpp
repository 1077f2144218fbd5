// A disk that fills while a program writes its outputs: on a 64 KiB tmpfs filled up to a few KiB,
// each writer (the frame PNG, the stats JSON, --video, --frames-out, a bake file, merged shards)
// must fail with exit 1, name the file and the system's reason, and leave neither a partial file
// under the final name nor its temporary. Needs root to mount; skipped otherwise.
#include "tests/apps/run_program.h"

#include <gtest/gtest.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sys/mount.h>
#include <unistd.h>
#include <vector>

namespace {

namespace fs = std::filesystem;
using phantom::testing::freshDirectory;
using phantom::testing::runProgramSplit;
using phantom::testing::SplitRun;

// Left free, so that a writer gets part of its bytes on disk before the disk is full.
constexpr size_t kFreeBytes = 4096;

// A 64 KiB tmpfs at `dir`/disk, filled with a filler file until `leave` bytes are left.
class SmallDisk : public ::testing::Test {
protected:
    void mountFull(const std::string& name, size_t leave = kFreeBytes) {
        dir_ = freshDirectory("fault-disk-" + name);
        disk_ = dir_ / "disk";
        fs::create_directories(disk_);
        if (::geteuid() != 0) GTEST_SKIP() << "mounting a small tmpfs needs root";
        if (::mount("tmpfs", disk_.c_str(), "tmpfs", 0, "size=64k") != 0) {
            GTEST_SKIP() << "cannot mount a 64 KiB tmpfs at " << disk_ << ": " << std::strerror(errno);
        }
        mounted_ = true;
        std::ofstream filler(disk_ / "filler", std::ios::binary);
        const std::vector<char> block(1024, 'x');
        while (fs::space(disk_).available > leave && filler.write(block.data(), block.size())) filler.flush();
    }
    void TearDown() override {
        if (mounted_) ::umount(disk_.c_str());
    }

    // Only the filler is left on the disk.
    void expectNothingWritten() const {
        std::vector<std::string> left;
        for (const auto& entry : fs::recursive_directory_iterator(disk_)) {
            if (!entry.is_directory() && entry.path().filename() != "filler") left.push_back(entry.path().string());
        }
        EXPECT_TRUE(left.empty()) << "left on the full disk: " << (left.empty() ? "" : left.front());
    }

    void expectFullDiskError(const SplitRun& run, const fs::path& file) const {
        EXPECT_EQ(run.exitCode, 1) << run.out << run.err;
        EXPECT_NE(run.err.find("cannot write '" + file.string() + "'"), std::string::npos) << run.err;
        EXPECT_NE(run.err.find("No space left on device"), std::string::npos) << run.err;
        expectNothingWritten();
    }

    fs::path dir_, disk_;
    bool mounted_ = false;
};

const std::string kBunny = "'" PHANTOM_TEST_DATA "/meshes/stanford_bun_zipper_res4.ply'";

TEST_F(SmallDisk, FramePngIsRefusedByName) {
    mountFull("png");
    const fs::path out = disk_ / "out";
    // 1024x768 of the demo's gradient and triangle encodes to about 35 KB, well over the 4 KiB left.
    const SplitRun run = runProgramSplit(PHANTOM_HMD_PATH, "--device llvmpipe --frames 2 --size 1024x768 --out '" + out.string() + "'", dir_);
    expectFullDiskError(run, out / "frame.png");
}

TEST_F(SmallDisk, VideoIsRefusedByName) {
    mountFull("video");
    const fs::path video = disk_ / "demo.mp4";
    // Ten frames of 1024x768 take far more than the 4 KiB left; VideoWriter itself reports no
    // write error, so this is the check of the file read back before its rename.
    const SplitRun run = runProgramSplit(PHANTOM_HMD_PATH, "--device llvmpipe --frames 10 --size 1024x768 --out out --video '" +
                                                               video.string() + "'", dir_);
    EXPECT_EQ(run.exitCode, 1) << run.out << run.err;
    EXPECT_NE(run.err.find("cannot write '" + video.string() + "'"), std::string::npos) << run.err;
    expectNothingWritten();
}

TEST_F(SmallDisk, FrameSequenceIsRefusedByName) {
    mountFull("frames");
    const fs::path frames = disk_ / "frames";
    const SplitRun run = runProgramSplit(PHANTOM_HMD_PATH, "--device llvmpipe --frames 2 --size 1024x768 --out out --frames-out '" +
                                                               frames.string() + "'", dir_);
    expectFullDiskError(run, frames / "frame_000000.png");
}

TEST_F(SmallDisk, StatsJsonIsRefusedByName) {
    mountFull("stats", 0);  // the stats (about 1 KB) would fit in the 4 KiB
    const fs::path stats = disk_ / "stats.json";
    const SplitRun run = runProgramSplit(PHANTOM_HMD_PATH, "--device llvmpipe --frames 2 --size 64x48 --out out --stats '" + stats.string() + "'", dir_);
    expectFullDiskError(run, stats);
    EXPECT_TRUE(fs::exists(dir_ / "out" / "frame.png")) << "the frame, on a disk with room, is still written";
}

TEST_F(SmallDisk, BakeFileIsRefusedByName) {
    mountFull("bake");
    const fs::path bake = disk_ / "bunny.bake";
    const SplitRun run = runProgramSplit(PHANTOM_BAKE_PATH, kBunny + " --samples 16 --order 4 --out '" + bake.string() + "'", dir_);
    expectFullDiskError(run, bake);
}

TEST_F(SmallDisk, MergedShardsAreRefusedByName) {
    mountFull("merge");
    for (int i = 0; i < 2; ++i) {
        const SplitRun shard = runProgramSplit(PHANTOM_BAKE_PATH, kBunny + " --samples 16 --order 4 --shard " + std::to_string(i) +
                                                                  "/2 --out s" + std::to_string(i) + ".bake", dir_);
        ASSERT_EQ(shard.exitCode, 0) << shard.err;
    }
    const fs::path merged = disk_ / "merged.bake";
    const SplitRun run = runProgramSplit(PHANTOM_BAKE_PATH, "merge s0.bake s1.bake --out '" + merged.string() + "'", dir_);
    expectFullDiskError(run, merged);
}

}  // namespace
