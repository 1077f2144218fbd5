// The camera going away mid-run (a camera unplugged, a video cut short, an image sequence with
// frames missing: engine/track/capture.h's missing frames). The run goes on drawing the black
// frames: the tracking holds its last pose for the scene's hold_frames, then is lost and virtual
// content is hidden. Then, as --on-input-loss says, the run ends (end), or waits for the input to
// come back (wait) for up to --input-wait seconds of the run's clock, and ends when it does not.
#pragma once

#include "engine/track/capture.h"
#include "engine/track/tracking_state.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace phantom::apps {

enum class OnInputLoss { End, Wait };

struct InputLossOptions {
    OnInputLoss action = OnInputLoss::End;
    double waitSeconds = 10;  // with Wait: how long a loss may last
};

class InputLoss {
public:
    explicit InputLoss(const InputLossOptions& options) : options_(options) {}

    // For each frame drawn: its camera frame, its time on the run's clock (capture time for a
    // camera, frame number at the playback rate for a file) and the tracking status it was drawn
    // with. False when the run stops after this frame.
    bool keepGoing(const track::CapturedFrame& frame, double seconds, track::TrackingStatus status);

    // Non-empty when the loss ended the run: the message for stderr (the input, the frame, why
    // and what was done), for an exit code of 1.
    std::string failure(const std::string& input) const;
    // The losses, for --stats: frame, reason, frames held and lost, outcome.
    nlohmann::json toJson() const;

private:
    struct Loss {
        uint64_t firstSequence = 0;
        std::string reason;
        double startSeconds = 0;
        uint64_t frames = 0, held = 0, lost = 0;
        std::string outcome = "open";  // resumed, ended (--on-input-loss end), timed out (wait), open at the run's end
    };

    InputLossOptions options_;
    std::vector<Loss> losses_;
    bool inLoss_ = false;
    bool stopped_ = false;
};

}  // namespace phantom::apps
