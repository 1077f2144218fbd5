#include "engine/track/marker_map.h"

#include <opencv2/calib3d.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

namespace phantom::track {

MarkerMap::MarkerMap(std::vector<MappedTag> tags) : tags_(std::move(tags)) {
    if (tags_.empty()) throw std::invalid_argument("a marker map needs at least one tag");
    std::set<int> seen;
    for (const MappedTag& tag : tags_) {
        if (!seen.insert(tag.id).second) throw std::invalid_argument("marker map: tag id " + std::to_string(tag.id) + " appears more than once");
        if (!(tag.size > 0)) throw std::invalid_argument("marker map: tag " + std::to_string(tag.id) + " has a size that is not positive");
    }
}

MarkerMap MarkerMap::singleTag(int id, double size) { return MarkerMap({MappedTag{id, size, Pose{}}}); }

const MappedTag* MarkerMap::find(int id) const {
    const auto it = std::find_if(tags_.begin(), tags_.end(), [id](const MappedTag& t) { return t.id == id; });
    return it == tags_.end() ? nullptr : &*it;
}

Pose compose(const Pose& a, const Pose& b) {
    Pose result;
    result.rotation = a.rotation * b.rotation;
    result.translation = a.rotation * b.translation + a.translation;
    return result;
}

Pose inverse(const Pose& pose) {
    Pose result;
    result.rotation = pose.rotation.t();
    result.translation = -(result.rotation * pose.translation);
    return result;
}

namespace {

struct Correspondences {
    std::vector<cv::Point3d> world;
    std::vector<cv::Point2d> image;
};

double rmsError(const Pose& cameraFromWorld, const Correspondences& points, const Calibration& calibration) {
    cv::Mat rvec;
    cv::Rodrigues(cv::Mat(cameraFromWorld.rotation), rvec);
    std::vector<cv::Point2d> projected;
    cv::projectPoints(points.world, rvec, cv::Mat(cameraFromWorld.translation), cv::Mat(calibration.cameraMatrix),
                      cv::Mat(calibration.distortion, true), projected);
    double sum = 0;
    for (size_t i = 0; i < projected.size(); ++i) {
        const cv::Point2d d = projected[i] - points.image[i];
        sum += d.dot(d);
    }
    return std::sqrt(sum / static_cast<double>(projected.size()));
}

// A candidate behind the camera for some corner can reproject well but is no pose at all.
bool inFront(const Pose& cameraFromWorld, const Correspondences& points) {
    return std::all_of(points.world.begin(), points.world.end(), [&](const cv::Point3d& p) {
        return (cameraFromWorld.rotation * cv::Vec3d(p.x, p.y, p.z) + cameraFromWorld.translation)[2] > 0;
    });
}

}  // namespace

std::optional<CameraPose> estimateCameraPose(const std::vector<TagDetection>& detections, const MarkerMap& map,
                                             const Calibration& calibration, const std::optional<Pose>& previous,
                                             double ambiguityPixels) {
    Correspondences points;
    std::vector<Pose> candidates;  // camera-from-world
    CameraPose result;
    std::optional<TagPose> onlyTag;
    for (const TagDetection& detection : detections) {
        const MappedTag* tag = map.find(detection.id);
        if (!tag || std::find(result.idsUsed.begin(), result.idsUsed.end(), detection.id) != result.idsUsed.end()) continue;
        const std::array<cv::Point3d, 4> corners = tagCorners(tag->size);
        for (size_t k = 0; k < corners.size(); ++k) {
            const cv::Vec3d world = tag->worldFromTag.rotation * cv::Vec3d(corners[k].x, corners[k].y, corners[k].z) + tag->worldFromTag.translation;
            points.world.emplace_back(world[0], world[1], world[2]);
            points.image.push_back(detection.corners[k]);
        }
        const Pose tagFromWorld = inverse(tag->worldFromTag);
        std::optional<Pose> previousTag;
        if (previous) previousTag = compose(*previous, tag->worldFromTag);
        const TagPose tagPose = estimateTagPose(detection, calibration, {tag->size, ambiguityPixels}, previousTag);
        candidates.push_back(compose(tagPose.chosen, tagFromWorld));
        candidates.push_back(compose(tagPose.other, tagFromWorld));
        result.idsUsed.push_back(detection.id);
        onlyTag = tagPose;
    }
    if (result.idsUsed.empty()) return std::nullopt;
    std::sort(result.idsUsed.begin(), result.idsUsed.end());

    Pose guess = candidates.front();
    if (result.idsUsed.size() == 1) {
        result.ambiguous = onlyTag->ambiguous;
    } else {
        if (previous) candidates.push_back(*previous);
        double best = std::numeric_limits<double>::infinity();
        for (const Pose& candidate : candidates) {
            if (!inFront(candidate, points)) continue;
            const double error = rmsError(candidate, points, calibration);
            if (error < best) {
                best = error;
                guess = candidate;
            }
        }
    }

    cv::Mat rvec, tvec(guess.translation, true);
    cv::Rodrigues(cv::Mat(guess.rotation), rvec);
    cv::solvePnPRefineLM(points.world, points.image, cv::Mat(calibration.cameraMatrix), cv::Mat(calibration.distortion, true), rvec, tvec);
    cv::Mat rotation;
    cv::Rodrigues(rvec, rotation);
    result.cameraFromWorld.rotation = cv::Matx33d(rotation);
    result.cameraFromWorld.translation = cv::Vec3d(tvec);
    result.cameraFromWorld.reprojectionError = rmsError(result.cameraFromWorld, points, calibration);
    return result;
}

}  // namespace phantom::track
