// Tracking loss: when a frame gives no pose the last one is held for `holdFrames` frames (a tag
// briefly occluded or blurred), then the track is lost and there is no pose at all, so virtual
// content is hidden rather than drawn at a stale or garbage pose.
#pragma once

#include "engine/track/tag_pose.h"

#include <cstdint>
#include <optional>

namespace phantom::track {

enum class TrackingStatus { Tracked, Held, Lost };

const char* toString(TrackingStatus status);

struct TrackingUpdate {
    TrackingStatus status = TrackingStatus::Lost;
    std::optional<Pose> pose;  // empty exactly when Lost
    uint64_t framesSinceSeen = 0;  // 0 when Tracked; while never seen, the frames so far
};

class TrackingState {
public:
    explicit TrackingState(int holdFrames);  // throws std::invalid_argument when negative

    TrackingUpdate update(const std::optional<Pose>& pose);
    TrackingStatus status() const { return last_.status; }

private:
    uint64_t holdFrames_;
    std::optional<Pose> held_;
    TrackingUpdate last_;
};

}  // namespace phantom::track
