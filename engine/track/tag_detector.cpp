#include "engine/track/tag_detector.h"

extern "C" {
#include <apriltag/apriltag.h>
#include <apriltag/tag16h5.h>
#include <apriltag/tag25h9.h>
#include <apriltag/tag36h11.h>
#include <apriltag/tagStandard41h12.h>
}

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace phantom::track {

int minimumDetectableSide(const DetectorSettings& settings) {
    constexpr int kThresholdTile = 4;
    return kThresholdTile * std::max(2, static_cast<int>(std::ceil(settings.decimate)));
}

void checkDetectableSize(const DetectorSettings& settings, const std::string& source, int width, int height) {
    const int side = minimumDetectableSide(settings);
    if (width < side || height < side) {
        std::ostringstream problem;
        problem << source << " is " << width << "x" << height << ": tag detection needs at least " << side << "x" << side
                << " pixels (8, and 4 x the decimation " << settings.decimate << ")";
        throw std::invalid_argument(problem.str());
    }
}

struct TagDetector::Impl {
    apriltag_family_t* family = nullptr;
    void (*destroyFamily)(apriltag_family_t*) = nullptr;
    apriltag_detector_t* detector = nullptr;
};

TagDetector::TagDetector(const DetectorSettings& settings) : settings_(settings), impl_(std::make_unique<Impl>()) {
    if (settings.family == "tag36h11") {
        impl_->family = tag36h11_create();
        impl_->destroyFamily = tag36h11_destroy;
    } else if (settings.family == "tag25h9") {
        impl_->family = tag25h9_create();
        impl_->destroyFamily = tag25h9_destroy;
    } else if (settings.family == "tag16h5") {
        impl_->family = tag16h5_create();
        impl_->destroyFamily = tag16h5_destroy;
    } else if (settings.family == "tagStandard41h12") {
        impl_->family = tagStandard41h12_create();
        impl_->destroyFamily = tagStandard41h12_destroy;
    } else {
        throw std::invalid_argument("unknown AprilTag family '" + settings.family +
                                    "' (tag36h11, tag25h9, tag16h5, tagStandard41h12)");
    }
    if (!(settings.decimate >= 1.0f)) throw std::invalid_argument("decimate must be at least 1");
    if (!(settings.sigma >= 0.0f)) throw std::invalid_argument("sigma must not be negative");
    if (settings.threads < 1) throw std::invalid_argument("threads must be at least 1");
    impl_->detector = apriltag_detector_create();
    apriltag_detector_add_family(impl_->detector, impl_->family);
    impl_->detector->quad_decimate = settings.decimate;
    impl_->detector->quad_sigma = settings.sigma;
    impl_->detector->refine_edges = settings.refineEdges;
    impl_->detector->decode_sharpening = settings.sharpening;
    impl_->detector->nthreads = settings.threads;
}

TagDetector::~TagDetector() {
    if (impl_->detector) apriltag_detector_destroy(impl_->detector);
    if (impl_->family) impl_->destroyFamily(impl_->family);
}

std::vector<TagDetection> TagDetector::detect(const cv::Mat& gray) const {
    if (gray.empty() || gray.type() != CV_8UC1) throw std::invalid_argument("tag detection needs an 8-bit grey image");
    checkDetectableSize(settings_, "the image", gray.cols, gray.rows);
    cv::Mat continuous = gray.isContinuous() ? gray : gray.clone();
    image_u8_t image{continuous.cols, continuous.rows, static_cast<int32_t>(continuous.step), continuous.data};
    zarray_t* found = apriltag_detector_detect(impl_->detector, &image);
    std::vector<TagDetection> detections;
    for (int i = 0; i < zarray_size(found); ++i) {
        apriltag_detection_t* d = nullptr;
        zarray_get(found, i, &d);
        TagDetection detection;
        detection.id = d->id;
        detection.decisionMargin = d->decision_margin;
        detection.hamming = d->hamming;
        // apriltag puts the origin at the corner of the first pixel; OpenCV (and the calibration)
        // at its centre.
        for (int k = 0; k < 4; ++k) detection.corners[k] = {d->p[k][0] - 0.5, d->p[k][1] - 0.5};
        detections.push_back(detection);
    }
    apriltag_detections_destroy(found);
    std::sort(detections.begin(), detections.end(), [](const TagDetection& a, const TagDetection& b) {
        if (a.id != b.id) return a.id < b.id;
        if (a.corners[0].x != b.corners[0].x) return a.corners[0].x < b.corners[0].x;
        return a.corners[0].y < b.corners[0].y;
    });
    return detections;
}

}  // namespace phantom::track
