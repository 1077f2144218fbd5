#include "engine/track/tracking_state.h"

#include <stdexcept>
#include <string>

namespace phantom::track {

const char* toString(TrackingStatus status) {
    switch (status) {
    case TrackingStatus::Tracked: return "tracked";
    case TrackingStatus::Held: return "held";
    case TrackingStatus::Lost: return "lost";
    }
    return "unknown";
}

TrackingState::TrackingState(int holdFrames) {
    if (holdFrames < 0) throw std::invalid_argument("holdFrames must not be negative (got " + std::to_string(holdFrames) + ")");
    holdFrames_ = static_cast<uint64_t>(holdFrames);
}

TrackingUpdate TrackingState::update(const std::optional<Pose>& pose) {
    if (pose) {
        held_ = pose;
        last_ = TrackingUpdate{TrackingStatus::Tracked, pose, 0};
        return last_;
    }
    const uint64_t since = last_.framesSinceSeen + 1;
    if (held_ && since <= holdFrames_) {
        last_ = TrackingUpdate{TrackingStatus::Held, held_, since};
    } else {
        held_.reset();
        last_ = TrackingUpdate{TrackingStatus::Lost, std::nullopt, since};
    }
    return last_;
}

}  // namespace phantom::track
