// Tracking loss: a missing pose is held for holdFrames frames, then the track is lost with no pose.
#include "engine/track/tracking_state.h"

#include <gtest/gtest.h>

namespace phantom::track {
namespace {

TEST(TrackingState, HoldsTheLastPoseForHoldFramesThenIsLost) {
    TrackingState state(3);
    EXPECT_EQ(state.update(std::nullopt).status, TrackingStatus::Lost);  // never seen
    const Pose seen{cv::Matx33d::eye(), {0.1, 0.2, 0.3}, 0};
    TrackingUpdate update = state.update(seen);
    EXPECT_EQ(update.status, TrackingStatus::Tracked);
    EXPECT_EQ(update.framesSinceSeen, 0u);
    for (uint64_t i = 1; i <= 3; ++i) {
        update = state.update(std::nullopt);
        EXPECT_EQ(update.status, TrackingStatus::Held) << i;
        ASSERT_TRUE(update.pose.has_value());
        EXPECT_EQ(update.pose->translation, seen.translation);
        EXPECT_EQ(update.framesSinceSeen, i);
    }
    for (uint64_t i = 4; i <= 6; ++i) {
        update = state.update(std::nullopt);
        EXPECT_EQ(update.status, TrackingStatus::Lost) << i;
        EXPECT_FALSE(update.pose.has_value());
        EXPECT_EQ(update.framesSinceSeen, i);
    }
    const Pose again{cv::Matx33d::eye(), {0.4, 0.5, 0.6}, 0};
    update = state.update(again);
    EXPECT_EQ(update.status, TrackingStatus::Tracked);
    EXPECT_EQ(update.pose->translation, again.translation);
    EXPECT_EQ(update.framesSinceSeen, 0u);
}

TEST(TrackingState, ZeroHoldFramesLosesAtOnceAndNegativeIsAnError) {
    TrackingState state(0);
    state.update(Pose{});
    EXPECT_EQ(state.update(std::nullopt).status, TrackingStatus::Lost);
    EXPECT_THROW(TrackingState(-1), std::invalid_argument);
    EXPECT_STREQ(toString(TrackingStatus::Held), "held");
}

}  // namespace
}  // namespace phantom::track
