#include "engine/track/phantom_trace.h"

#include "engine/io/atomic_file.h"

#include <opencv2/calib3d.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace phantom::track {
namespace {

constexpr double kMinimumGrazingDegrees = 0.5;

double cross(const cv::Point2d& o, const cv::Point2d& a, const cv::Point2d& b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

double signedArea(const std::vector<cv::Point2d>& p) {
    double area = 0;
    for (size_t i = 0; i < p.size(); ++i) area += p[i].x * p[(i + 1) % p.size()].y - p[(i + 1) % p.size()].x * p[i].y;
    return area / 2;
}

bool segmentsCross(const cv::Point2d& a, const cv::Point2d& b, const cv::Point2d& c, const cv::Point2d& d) {
    const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
    return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 && d4 != 0;
}

}  // namespace

cv::Point2d backProject(const cv::Matx34d& m, const cv::Point2d& pixel) {
    const double x = pixel.x, y = pixel.y;
    const std::string where = "the view ray through pixel (" + std::to_string(x) + ", " + std::to_string(y) + ")";
    // The ray's direction in the marker frame, (K R)^-1 (x, y, 1): grazing rays give points that a
    // fraction of a pixel moves by metres, and parallel ones none at all.
    const cv::Matx33d left(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2));
    const cv::Vec3d ray = left.inv() * cv::Vec3d(x, y, 1.0);
    const double grazing = std::asin(std::min(1.0, std::abs(ray[2]) / cv::norm(ray))) * 180.0 / 3.14159265358979323846;
    if (grazing < kMinimumGrazingDegrees) {
        throw TraceError(where + " is " + std::to_string(grazing) + " degrees from the marker plane: " +
                         (grazing < 1e-9 ? "parallel to it" : "nearly parallel"));
    }
    const double a = m(2, 3) * x - m(0, 3), b = m(0, 0) - m(2, 0) * x, c = m(0, 1) - m(2, 1) * x;
    const double d = m(2, 3) * y - m(1, 3), e = m(1, 0) - m(2, 0) * y, f = m(1, 1) - m(2, 1) * y;
    const double determinant = b * f - c * e;
    const cv::Point2d point{(a * f - c * d) / determinant, (b * d - a * e) / determinant};
    const double depth = m(2, 0) * point.x + m(2, 1) * point.y + m(2, 3);
    if (!(depth > 0) || !std::isfinite(point.x) || !std::isfinite(point.y)) {
        throw TraceError(where + " meets the marker plane behind the camera");
    }
    return point;
}

std::vector<uint32_t> triangulatePolygon(const std::vector<cv::Point2d>& input) {
    std::vector<cv::Point2d> polygon;
    for (const cv::Point2d& p : input) {
        if (polygon.empty() || cv::norm(p - polygon.back()) > 0) polygon.push_back(p);
    }
    if (polygon.size() > 1 && cv::norm(polygon.front() - polygon.back()) == 0) polygon.pop_back();
    if (polygon.size() < 3) throw TraceError("the traced polygon needs at least three distinct points");
    const double area = signedArea(polygon);
    double extent = 0;
    for (const cv::Point2d& p : polygon) extent = std::max({extent, std::abs(p.x), std::abs(p.y)});
    if (std::abs(area) <= 1e-12 * std::max(extent * extent, 1e-300)) throw TraceError("the traced polygon has no area");
    const size_t n = polygon.size();
    for (size_t i = 0; i < n; ++i) {
        for (size_t j = i + 2; j < n; ++j) {
            if (i == 0 && j == n - 1) continue;
            if (segmentsCross(polygon[i], polygon[(i + 1) % n], polygon[j], polygon[(j + 1) % n])) {
                throw TraceError("the traced polygon crosses itself (edges " + std::to_string(i) + " and " + std::to_string(j) + ")");
            }
        }
    }
    const double orientation = area > 0 ? 1.0 : -1.0;
    std::vector<uint32_t> remaining(n), triangles;
    for (uint32_t i = 0; i < n; ++i) remaining[i] = i;
    while (remaining.size() > 3) {
        bool clipped = false;
        for (size_t k = 0; k < remaining.size() && !clipped; ++k) {
            const uint32_t ia = remaining[(k + remaining.size() - 1) % remaining.size()], ib = remaining[k],
                           ic = remaining[(k + 1) % remaining.size()];
            const cv::Point2d &a = polygon[ia], &b = polygon[ib], &c = polygon[ic];
            if (orientation * cross(a, b, c) <= 0) continue;  // reflex or degenerate corner
            bool containsOther = false;
            for (uint32_t other : remaining) {
                if (other == ia || other == ib || other == ic) continue;
                const cv::Point2d& p = polygon[other];
                if (orientation * cross(a, b, p) >= 0 && orientation * cross(b, c, p) >= 0 && orientation * cross(c, a, p) >= 0) {
                    containsOther = true;
                    break;
                }
            }
            if (containsOther) continue;
            triangles.insert(triangles.end(), {ia, ib, ic});
            remaining.erase(remaining.begin() + static_cast<std::ptrdiff_t>(k));
            clipped = true;
        }
        if (!clipped) throw TraceError("the traced polygon could not be triangulated (is it simple?)");
    }
    triangles.insert(triangles.end(), remaining.begin(), remaining.end());
    if (orientation < 0) {
        for (size_t t = 0; t < triangles.size(); t += 3) std::swap(triangles[t + 1], triangles[t + 2]);
    }
    return triangles;  // counter-clockwise seen from +Z
}

scene::Mesh planarMesh(const std::vector<cv::Point2d>& polygon, double maxEdge) {
    scene::Mesh mesh;
    mesh.source = "traced polygon";
    std::vector<uint32_t> triangles = triangulatePolygon(polygon);
    std::vector<cv::Point2d> points = polygon;
    if (points.size() > 1 && cv::norm(points.front() - points.back()) == 0) points.pop_back();
    if (maxEdge > 0) {
        std::map<std::pair<uint32_t, uint32_t>, uint32_t> midpoints;
        auto midpoint = [&](uint32_t a, uint32_t b) {
            const auto key = std::minmax(a, b);
            auto found = midpoints.find(key);
            if (found != midpoints.end()) return found->second;
            points.push_back((points[a] + points[b]) * 0.5);
            const auto index = static_cast<uint32_t>(points.size() - 1);
            midpoints[key] = index;
            return index;
        };
        for (int level = 0; level < 16; ++level) {
            double longest = 0;
            for (size_t t = 0; t < triangles.size(); t += 3) {
                for (int k = 0; k < 3; ++k) longest = std::max(longest, cv::norm(points[triangles[t + k]] - points[triangles[t + (k + 1) % 3]]));
            }
            if (longest <= maxEdge) break;
            if (4 * triangles.size() / 3 > kMaxTracedTriangles) {
                std::ostringstream problem;
                problem << "subdividing to edges of " << maxEdge << " m would make more than " << kMaxTracedTriangles
                        << " triangles; the smallest edge within that bound here is " << longest << " m";
                throw std::invalid_argument(problem.str());
            }
            std::vector<uint32_t> finer;
            for (size_t t = 0; t < triangles.size(); t += 3) {
                const uint32_t a = triangles[t], b = triangles[t + 1], c = triangles[t + 2];
                const uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
                finer.insert(finer.end(), {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca});
            }
            triangles = std::move(finer);
        }
    }
    for (const cv::Point2d& p : points) {
        mesh.positions.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y), 0.0f);
        mesh.normals.emplace_back(0.0f, 0.0f, 1.0f);
    }
    mesh.indices = std::move(triangles);
    return mesh;
}

void writeObj(const std::string& path, const scene::Mesh& mesh) {
    std::ostringstream out;
    out.precision(9);
    out << "# phantom traced from a marker plane (metres, marker frame)\n";
    for (const auto& p : mesh.positions) out << "v " << p.x << " " << p.y << " " << p.z << "\n";
    for (const auto& n : mesh.normals) out << "vn " << n.x << " " << n.y << " " << n.z << "\n";
    for (size_t t = 0; t < mesh.indices.size(); t += 3) {
        out << "f";
        for (int k = 0; k < 3; ++k) out << " " << mesh.indices[t + k] + 1 << "//" << mesh.indices[t + k] + 1;
        out << "\n";
    }
    io::writeFileAtomically(path, out.str());
}

std::vector<cv::Point2d> backProjectPixels(const std::vector<cv::Point2d>& pixels, const Calibration& calibration,
                                           const Pose& cameraFromTag) {
    cv::Matx34d rt;
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) rt(r, c) = cameraFromTag.rotation(r, c);
        rt(r, 3) = cameraFromTag.translation[r];
    }
    const cv::Matx34d m = calibration.cameraMatrix * rt;
    std::vector<cv::Point2d> undistorted, onPlane;
    cv::undistortPoints(pixels, undistorted, cv::Mat(calibration.cameraMatrix), cv::Mat(calibration.distortion, true),
                        cv::noArray(), cv::Mat(calibration.cameraMatrix));
    for (const cv::Point2d& p : undistorted) onPlane.push_back(backProject(m, p));
    return onPlane;
}

}  // namespace phantom::track
