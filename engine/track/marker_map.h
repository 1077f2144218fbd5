// A marker map: several tags with known poses in the world, and the one camera pose that explains
// the corners of every mapped tag in view. A single tag whose world pose is the identity is the
// one-marker case (the world is the tag's frame).
#pragma once

#include "engine/track/calibration.h"
#include "engine/track/tag_detector.h"
#include "engine/track/tag_pose.h"

#include <optional>
#include <vector>

namespace phantom::track {

struct MappedTag {
    int id = 0;
    double size = 0.1;  // edge of the black square, metres
    Pose worldFromTag;  // its reprojectionError is unused
};

class MarkerMap {
public:
    // Throws std::invalid_argument for an empty map, a duplicated id or a size that is not positive.
    explicit MarkerMap(std::vector<MappedTag> tags);
    static MarkerMap singleTag(int id, double size);  // world = the tag's frame

    const MappedTag* find(int id) const;  // nullptr when the id is not mapped
    const std::vector<MappedTag>& tags() const { return tags_; }

private:
    std::vector<MappedTag> tags_;
};

struct CameraPose {
    Pose cameraFromWorld;  // reprojectionError: RMS over every corner used, pixels
    std::vector<int> idsUsed;  // ascending
    bool ambiguous = false;  // one tag used, and both of its planar candidates fit about equally well
};

// Detections of ids not in the map, and repeats of an id already used, are ignored; nullopt when no
// mapped tag is in view. The initial guess is the single-tag IPPE candidate (or `previous`) that
// best reprojects every used corner; with one tag, the candidate closer to `previous`
// (estimateTagPose). It is then refined by Levenberg-Marquardt over all corners, with the
// calibration's distortion.
std::optional<CameraPose> estimateCameraPose(const std::vector<TagDetection>& detections, const MarkerMap& map,
                                             const Calibration& calibration, const std::optional<Pose>& previous,
                                             double ambiguityPixels = 1.0);

// a * b for rigid transforms, and the inverse of one.
Pose compose(const Pose& a, const Pose& b);
Pose inverse(const Pose& pose);

}  // namespace phantom::track
