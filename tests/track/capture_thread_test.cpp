// The capture thread with fake sources whose frames are numbered: latest wins and every frame is
// either taken or counted as dropped; a file is never read ahead by more than one frame and loses
// nothing; pacing a file as a live camera drops what is not taken; a source's exception reaches
// the caller.
#include "engine/track/capture_thread.h"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

namespace phantom::track {
namespace {

using namespace std::chrono_literals;

class CountingSource final : public CaptureSource {
public:
    CountingSource(uint64_t frames, bool isLive, std::atomic<uint64_t>* reads, std::optional<uint64_t> failAt = std::nullopt)
        : frames_(frames), live_(isLive), reads_(reads), failAt_(failAt) {}

    std::optional<CapturedFrame> read() override {
        if (failAt_ && next_ == *failAt_) throw CaptureError("counting source: frame " + std::to_string(next_) + " is unreadable");
        if (next_ == frames_) return std::nullopt;
        ++*reads_;
        return CapturedFrame{cv::Mat(2, 2, CV_8UC3, cv::Scalar::all(1)), next_++, std::chrono::steady_clock::now(), {}};
    }
    std::string describe() const override { return "counting source"; }
    bool live() const override { return live_; }
    cv::Size frameSize() const override { return {2, 2}; }

private:
    uint64_t frames_;
    bool live_;
    std::atomic<uint64_t>* reads_;
    std::optional<uint64_t> failAt_;
    uint64_t next_ = 0;
};

void waitForEnd(const CaptureThread& thread) {
    while (!thread.ended()) std::this_thread::sleep_for(1ms);
}

TEST(CaptureThread, ALiveSourceNotTakenFromKeepsOnlyTheNewestFrame) {
    std::atomic<uint64_t> reads = 0;
    CaptureThread thread(std::make_unique<CountingSource>(2000, true, &reads));
    waitForEnd(thread);
    const std::optional<CapturedFrame> frame = thread.takeLatest();
    ASSERT_TRUE(frame.has_value());
    EXPECT_EQ(frame->sequence, 1999u);
    EXPECT_EQ(thread.dropped(), 1999u);
    EXPECT_FALSE(thread.takeLatest().has_value());
    EXPECT_FALSE(thread.waitLatest(1ms).has_value());
}

TEST(CaptureThread, EveryLiveFrameIsTakenOrDroppedAndTakenOnesAscend) {
    std::atomic<uint64_t> reads = 0;
    CaptureThread thread(std::make_unique<CountingSource>(20000, true, &reads));
    uint64_t taken = 0;
    std::optional<uint64_t> last;
    for (;;) {
        std::optional<CapturedFrame> frame = thread.waitLatest(100ms);
        if (!frame) {
            if (thread.ended()) break;
            continue;
        }
        if (last) {
            EXPECT_GT(frame->sequence, *last);
        }
        last = frame->sequence;
        ++taken;
    }
    EXPECT_EQ(last, 19999u);
    EXPECT_EQ(taken + thread.dropped(), 20000u);
}

TEST(CaptureThread, AFileIsReadFrameAfterFrameWithoutDrops) {
    std::atomic<uint64_t> reads = 0;
    CaptureThread thread(std::make_unique<CountingSource>(50, false, &reads));
    uint64_t expected = 0;
    while (std::optional<CapturedFrame> frame = thread.waitLatest(10s)) {
        EXPECT_EQ(frame->sequence, expected);
        ++expected;
        std::this_thread::sleep_for(1ms);  // a slow renderer
        EXPECT_LE(reads.load(), expected + 1) << "read more than one frame ahead";
    }
    EXPECT_TRUE(thread.ended());
    EXPECT_EQ(expected, 50u);
    EXPECT_EQ(thread.dropped(), 0u);
}

TEST(CaptureThread, AFilePacedAsALiveCameraDropsWhatIsNotTaken) {
    std::atomic<uint64_t> reads = 0;
    CaptureThread thread(std::make_unique<CountingSource>(20, false, &reads), CaptureThreadOptions{2000});
    waitForEnd(thread);
    const std::optional<CapturedFrame> frame = thread.takeLatest();
    ASSERT_TRUE(frame.has_value());
    EXPECT_EQ(frame->sequence, 19u);
    EXPECT_EQ(thread.dropped(), 19u);
}

TEST(CaptureThread, ASourceErrorReachesTheCaller) {
    std::atomic<uint64_t> reads = 0;
    CaptureThread thread(std::make_unique<CountingSource>(50, false, &reads, 3));
    for (uint64_t i = 0; i < 3; ++i) {
        const std::optional<CapturedFrame> frame = thread.waitLatest(10s);
        ASSERT_TRUE(frame.has_value());
        EXPECT_EQ(frame->sequence, i);
    }
    try {
        thread.waitLatest(10s);
        ADD_FAILURE() << "no error";
    } catch (const CaptureError& e) {
        EXPECT_NE(std::string(e.what()).find("frame 3 is unreadable"), std::string::npos) << e.what();
    }
    EXPECT_THROW(thread.takeLatest(), CaptureError);
}

TEST(CaptureThread, StopsCleanlyWhileAnEndlessLiveSourceRuns) {
    std::atomic<uint64_t> reads = 0;
    {
        CaptureThread thread(std::make_unique<CountingSource>(UINT64_MAX, true, &reads));
        ASSERT_TRUE(thread.waitLatest(10s).has_value());
    }
    const uint64_t after = reads.load();
    std::this_thread::sleep_for(5ms);
    EXPECT_EQ(reads.load(), after);
}

TEST(CaptureThread, RejectsANegativePace) {
    std::atomic<uint64_t> reads = 0;
    EXPECT_THROW(CaptureThread(std::make_unique<CountingSource>(1, false, &reads), CaptureThreadOptions{-1}), std::invalid_argument);
}

}  // namespace
}  // namespace phantom::track
