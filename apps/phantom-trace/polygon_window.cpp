#include "apps/phantom-trace/polygon_window.h"

#include <opencv2/highgui.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdlib>
#include <stdexcept>

namespace phantom::apps {

namespace {

constexpr int kEnter = 13, kLineFeed = 10, kEscape = 27, kBackspace = 8, kDelete = 127;

struct Clicks {
    std::vector<cv::Point2d> points;
    bool changed = true;
};

void onMouse(int event, int x, int y, int, void* user) {
    auto* clicks = static_cast<Clicks*>(user);
    if (event == cv::EVENT_LBUTTONDOWN) {
        clicks->points.emplace_back(x, y);
        clicks->changed = true;
    } else if (event == cv::EVENT_RBUTTONDOWN && !clicks->points.empty()) {
        clicks->points.pop_back();
        clicks->changed = true;
    }
}

cv::Mat drawn(const cv::Mat& image, const std::vector<cv::Point2d>& points, const std::array<cv::Point2d, 4>& marker) {
    cv::Mat canvas;
    if (image.channels() == 1) {
        cv::cvtColor(image, canvas, cv::COLOR_GRAY2BGR);
    } else {
        canvas = image.clone();
    }
    for (size_t i = 0; i < marker.size(); ++i) {
        cv::line(canvas, marker[i], marker[(i + 1) % marker.size()], {0, 200, 0}, 2, cv::LINE_AA);
    }
    for (size_t i = 0; i < points.size(); ++i) {
        cv::circle(canvas, points[i], 4, {0, 0, 255}, cv::FILLED, cv::LINE_AA);
        if (i + 1 < points.size()) cv::line(canvas, points[i], points[i + 1], {0, 0, 255}, 1, cv::LINE_AA);
    }
    if (points.size() >= 3) cv::line(canvas, points.back(), points.front(), {0, 0, 160}, 1, cv::LINE_AA);
    cv::putText(canvas, "click the surface's outline; Enter: done, right click: undo, Esc: cancel", {10, 20},
                cv::FONT_HERSHEY_SIMPLEX, 0.5, {255, 255, 255}, 1, cv::LINE_AA);
    return canvas;
}

}  // namespace

std::optional<std::vector<cv::Point2d>> tracePolygonInWindow(const cv::Mat& image, const std::string& title,
                                                             const std::array<cv::Point2d, 4>& markerCorners) {
    if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY")) {
        throw std::runtime_error("--interactive needs a display (DISPLAY is not set); give the outline with --polygon");
    }
    Clicks clicks;
    cv::namedWindow(title, cv::WINDOW_AUTOSIZE);
    cv::setMouseCallback(title, onMouse, &clicks);
    for (;;) {
        if (clicks.changed) {
            cv::imshow(title, drawn(image, clicks.points, markerCorners));
            clicks.changed = false;
        }
        const int key = cv::waitKey(30);
        if (key == kEscape) {
            cv::destroyWindow(title);
            return std::nullopt;
        }
        if ((key == kEnter || key == kLineFeed) && clicks.points.size() >= 3) break;
        if ((key == kBackspace || key == kDelete) && !clicks.points.empty()) {
            clicks.points.pop_back();
            clicks.changed = true;
        }
    }
    cv::destroyWindow(title);
    return clicks.points;
}

}  // namespace phantom::apps
