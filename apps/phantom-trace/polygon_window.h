// The paper's interactive tracing: the photo in a window, the marker outlined, and the user's
// clicks around the real surface collected as the polygon (left click adds a point, right click or
// Backspace removes the last, Enter finishes, Escape cancels).
#pragma once

#include <opencv2/core.hpp>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace phantom::apps {

// Throws std::runtime_error when no display is available. No value: the user cancelled.
std::optional<std::vector<cv::Point2d>> tracePolygonInWindow(const cv::Mat& image, const std::string& title,
                                                             const std::array<cv::Point2d, 4>& markerCorners);

}  // namespace phantom::apps
