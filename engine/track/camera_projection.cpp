#include "engine/track/camera_projection.h"

#include <stdexcept>

namespace phantom::track {

glm::dmat4 projectionFromIntrinsics(const cv::Matx33d& k, int width, int height, double nearPlane) {
    if (width <= 0 || height <= 0 || !(nearPlane > 0)) throw std::invalid_argument("projection needs a positive size and near plane");
    const double w = width, h = height;
    glm::dmat4 p(0.0);  // column-major: p[column][row]
    p[0][0] = 2 * k(0, 0) / w;
    p[1][0] = 2 * k(0, 1) / w;
    p[2][0] = 2 * (k(0, 2) + 0.5) / w - 1;
    p[1][1] = 2 * k(1, 1) / h;
    p[2][1] = 2 * (k(1, 2) + 0.5) / h - 1;
    p[2][2] = 1.0;
    p[3][2] = -nearPlane;
    p[2][3] = 1.0;
    return p;
}

glm::dmat4 viewFromPose(const cv::Matx33d& r, const cv::Vec3d& t) {
    glm::dmat4 v(1.0);
    for (int row = 0; row < 3; ++row) {
        for (int column = 0; column < 3; ++column) v[column][row] = r(row, column);
        v[3][row] = t[row];
    }
    return v;
}

}  // namespace phantom::track
