// Interactive phantom generation (the paper's tracing): screen points clicked on a real surface
// lying in the marker's plane Z = 0 are back-projected by the paper's 2x2 system, and the traced
// polygon becomes a planar, triangulated, optionally subdivided mesh with normals along the plane's.
#pragma once

#include "engine/scene/mesh.h"
#include "engine/track/calibration.h"
#include "engine/track/tag_pose.h"

#include <opencv2/core.hpp>

#include <stdexcept>
#include <vector>

namespace phantom::track {

class TraceError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// M = K [R | t]: pixel from marker-plane point. Solves for (X, Y) on Z = 0 with
//   A = B X + C Y, D = E X + F Y, A = M34 x - M14, B = M11 - M31 x, C = M12 - M32 x,
//   D = M34 y - M24, E = M21 - M31 y, F = M22 - M32 y (ARCHITECTURE §2, rows 3 and 4 of the
//   paper's 4x4 are row 3 here). Throws TraceError when the view ray is parallel to the plane,
//   within half a degree of it, or meets it behind the camera.
cv::Point2d backProject(const cv::Matx34d& m, const cv::Point2d& pixel);

// Pixels traced in a photo (distorted, as the camera saw them) onto the plane of the marker whose
// camera-from-tag pose was estimated in that photo: undistorted, then back-projected. Metres in
// the marker frame.
std::vector<cv::Point2d> backProjectPixels(const std::vector<cv::Point2d>& pixels, const Calibration& calibration,
                                           const Pose& cameraFromTag);

// Ear clipping of a simple polygon (either winding). Throws TraceError for fewer than three
// distinct points, zero area, or edges that cross.
std::vector<uint32_t> triangulatePolygon(const std::vector<cv::Point2d>& polygon);

// The polygon (in the marker plane, metres) as a mesh, its triangles split at edge midpoints
// until no edge is longer than `maxEdge` (0: no subdivision); normals +Z of the marker frame.
// The most triangles subdivision may make: each level quarters every triangle, so a tiny maxEdge
// would otherwise grow the mesh without bound.
constexpr size_t kMaxTracedTriangles = size_t{1} << 20;
// Throws std::invalid_argument, with the smallest maxEdge within the bound, when subdividing to
// maxEdge would make more than kMaxTracedTriangles.
scene::Mesh planarMesh(const std::vector<cv::Point2d>& polygon, double maxEdge);

// Writes an OBJ (positions, normals, faces) to a temporary name and renames it when whole.
void writeObj(const std::string& path, const scene::Mesh& mesh);

}  // namespace phantom::track
