// Interactive phantom generation: the 2x2 back-projection against forward projection, polygon
// triangulation against areas and point-in-polygon, and the degenerate cases.
#include "engine/track/phantom_trace.h"

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include <cmath>
#include <numbers>
#include <random>

namespace phantom::track {
namespace {

cv::Matx34d projectionMatrix(double tiltDegrees, double yawDegrees, const cv::Vec3d& t) {
    const cv::Matx33d k(600, 0, 320, 0, 600, 240, 0, 0, 1);
    cv::Mat r;
    cv::Rodrigues(cv::Vec3d((180 + tiltDegrees) * std::numbers::pi / 180, 0, yawDegrees * std::numbers::pi / 180), r);
    const cv::Matx33d rotation(r);
    cv::Matx34d rt;
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) rt(i, j) = rotation(i, j);
        rt(i, 3) = t[i];
    }
    return k * rt;
}

cv::Point2d project(const cv::Matx34d& m, const cv::Point2d& p) {
    const cv::Vec4d point(p.x, p.y, 0, 1);
    const cv::Vec3d h = m * point;
    return {h[0] / h[2], h[1] / h[2]};
}

TEST(PhantomTrace, ScreenToPlaneToScreenRoundTripsWithinAThousandthOfAPixel) {
    std::mt19937 random(11);
    std::uniform_real_distribution<double> planePoint(-0.3, 0.3);
    double worst = 0;
    for (double tilt : {0.0, 20.0, 45.0, 70.0, 80.0}) {
        for (double yaw : {0.0, 30.0, 125.0}) {
            const cv::Matx34d m = projectionMatrix(tilt, yaw, {0.02, -0.03, 1.2});
            for (int i = 0; i < 50; ++i) {
                const cv::Point2d onPlane(planePoint(random), planePoint(random));
                const cv::Point2d pixel = project(m, onPlane);
                const cv::Point2d back = backProject(m, pixel);
                worst = std::max(worst, cv::norm(project(m, back) - pixel));
            }
        }
    }
    EXPECT_LT(worst, 1e-3);
}

std::string traceError(const cv::Matx34d& m, const cv::Point2d& pixel) {
    try {
        backProject(m, pixel);
    } catch (const TraceError& error) {
        return error.what();
    }
    return "(no error)";
}

TEST(PhantomTrace, RaysAlongOrAwayFromThePlaneAreErrorsNotNaNs) {
    // A camera one metre above the plane looking level: the principal row is the horizon.
    const cv::Matx34d m = projectionMatrix(90.0, 0.0, {0.0, 1.0, 0.0});
    EXPECT_NE(traceError(m, {320.0, 240.0}).find("parallel to it"), std::string::npos) << traceError(m, {320.0, 240.0});
    EXPECT_NE(traceError(m, {320.0, 243.0}).find("nearly parallel"), std::string::npos) << traceError(m, {320.0, 243.0});
    EXPECT_NE(traceError(m, {320.0, 100.0}).find("behind the camera"), std::string::npos) << traceError(m, {320.0, 100.0});
    const cv::Point2d ground = backProject(m, {320.0, 400.0});  // 160 px below the horizon: 1 m x 600/160 ahead
    EXPECT_NEAR(std::hypot(ground.x, ground.y), 600.0 / 160.0, 1e-9);
}

double polygonArea(const std::vector<cv::Point2d>& p) {
    double a = 0;
    for (size_t i = 0; i < p.size(); ++i) a += p[i].x * p[(i + 1) % p.size()].y - p[(i + 1) % p.size()].x * p[i].y;
    return a / 2;
}

bool inside(const std::vector<cv::Point2d>& polygon, const cv::Point2d& q) {
    bool in = false;
    for (size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
        const cv::Point2d &a = polygon[i], &b = polygon[j];
        if ((a.y > q.y) != (b.y > q.y) && q.x < (b.x - a.x) * (q.y - a.y) / (b.y - a.y) + a.x) in = !in;
    }
    return in;
}

TEST(PhantomTrace, ConcaveClockwiseAndCounterClockwisePolygonsTriangulateExactly) {
    std::vector<cv::Point2d> lShape{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
    std::vector<cv::Point2d> star;
    for (int i = 0; i < 10; ++i) {
        const double r = i % 2 ? 0.4 : 1.0, a = 2 * std::numbers::pi * i / 10;
        star.emplace_back(r * std::cos(a), r * std::sin(a));
    }
    for (std::vector<cv::Point2d> polygon : {lShape, star}) {
        for (int winding = 0; winding < 2; ++winding) {
            if (winding) std::reverse(polygon.begin(), polygon.end());
            const std::vector<uint32_t> t = triangulatePolygon(polygon);
            ASSERT_EQ(t.size(), 3 * (polygon.size() - 2));
            double total = 0;
            for (size_t i = 0; i < t.size(); i += 3) {
                const double a = polygonArea({polygon[t[i]], polygon[t[i + 1]], polygon[t[i + 2]]});
                EXPECT_GT(a, 0) << "triangle " << i / 3 << " is not counter-clockwise";
                total += a;
                const cv::Point2d centroid = (polygon[t[i]] + polygon[t[i + 1]] + polygon[t[i + 2]]) / 3.0;
                EXPECT_TRUE(inside(polygon, centroid));
            }
            EXPECT_NEAR(total, std::abs(polygonArea(polygon)), 1e-12);
        }
    }
}

TEST(PhantomTrace, SubdivisionMeetsTheEdgeTargetAndKeepsTheArea) {
    const std::vector<cv::Point2d> square{{0, 0}, {0.5, 0}, {0.5, 0.5}, {0, 0.5}};
    const scene::Mesh mesh = planarMesh(square, 0.06);
    double longest = 0, area = 0;
    for (size_t t = 0; t < mesh.indices.size(); t += 3) {
        const glm::vec3 a = mesh.positions[mesh.indices[t]], b = mesh.positions[mesh.indices[t + 1]], c = mesh.positions[mesh.indices[t + 2]];
        for (auto [p, q] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}}) {
            longest = std::max(longest, static_cast<double>(std::hypot(p.x - q.x, p.y - q.y)));
        }
        area += 0.5 * ((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y));
    }
    EXPECT_LE(longest, 0.06);
    EXPECT_NEAR(area, 0.25, 1e-6);
    for (const glm::vec3& n : mesh.normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));
}

TEST(PhantomTrace, SelfIntersectingAndDegeneratePolygonsAreErrors) {
    EXPECT_THROW(triangulatePolygon({{0, 0}, {1, 1}, {1, 0}, {0, 1}}), TraceError);  // a bow tie
    EXPECT_THROW(triangulatePolygon({{0, 0}, {1, 1}, {2, 2}}), TraceError);          // collinear
    EXPECT_THROW(triangulatePolygon({{0, 0}, {0, 0}, {1, 1}}), TraceError);          // two distinct points
}

}  // namespace
}  // namespace phantom::track
