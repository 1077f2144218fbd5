#include "apps/phantom-hmd/input_loss.h"

#include <cstdio>

namespace phantom::apps {

bool InputLoss::keepGoing(const track::CapturedFrame& frame, double seconds, track::TrackingStatus status) {
    if (frame.missing.empty()) {
        if (inLoss_) {
            losses_.back().outcome = "resumed";
            std::printf("input back at frame %lu after %lu missing frame(s)\n", static_cast<unsigned long>(frame.sequence),
                        static_cast<unsigned long>(losses_.back().frames));
        }
        inLoss_ = false;
        return true;
    }
    if (!inLoss_) {
        losses_.push_back({frame.sequence, frame.missing, seconds, 0, 0, 0, "open"});
        inLoss_ = true;
        std::printf("input lost at frame %lu: %s\n", static_cast<unsigned long>(frame.sequence), frame.missing.c_str());
    }
    Loss& loss = losses_.back();
    ++loss.frames;
    if (status == track::TrackingStatus::Held) ++loss.held;
    if (status == track::TrackingStatus::Lost) ++loss.lost;
    if (options_.action == OnInputLoss::End && status == track::TrackingStatus::Lost) {
        loss.outcome = "ended";
    } else if (options_.action == OnInputLoss::Wait && seconds - loss.startSeconds >= options_.waitSeconds) {
        loss.outcome = "timed out";
    } else {
        return true;
    }
    stopped_ = true;
    return false;
}

std::string InputLoss::failure(const std::string& input) const {
    if (!stopped_) return {};
    const Loss& loss = losses_.back();
    std::string text = "input '" + input + "' lost at frame " + std::to_string(loss.firstSequence) + ": " + loss.reason +
                       "; tracking held " + std::to_string(loss.held) + " frame(s), then was lost; ";
    if (loss.outcome == "ended") return text + "the run ended (--on-input-loss end; --on-input-loss wait waits for it)";
    char seconds[32];
    std::snprintf(seconds, sizeof(seconds), "%g", options_.waitSeconds);
    return text + "it did not come back within --input-wait " + seconds + " s";
}

nlohmann::json InputLoss::toJson() const {
    nlohmann::json losses = nlohmann::json::array();
    uint64_t missing = 0;
    for (const Loss& loss : losses_) {
        losses.push_back({{"frame", loss.firstSequence},
                          {"reason", loss.reason},
                          {"frames", loss.frames},
                          {"held", loss.held},
                          {"lost", loss.lost},
                          {"outcome", loss.outcome}});
        missing += loss.frames;
    }
    return {{"on_loss", options_.action == OnInputLoss::End ? "end" : "wait"},
            {"wait_s", options_.waitSeconds},
            {"missing_frames", missing},
            {"losses", losses}};
}

}  // namespace phantom::apps
