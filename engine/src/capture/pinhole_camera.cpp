#include <facedrive/capture/pinhole_camera.h>

#include <cmath>
#include <numbers>

namespace fd {

PinholeCamera PinholeCamera::fromFov(double fovDegrees, int width, int height) {
    PinholeCamera c;
    c.focal = 0.5 * height / std::tan(0.5 * fovDegrees * std::numbers::pi / 180.0);
    c.cx = 0.5 * width, c.cy = 0.5 * height;
    return c;
}

Eigen::Matrix<double, 2, 3> PinholeCamera::jacobian(const Eigen::Vector3d& p) const {
    const double iz = 1.0 / -p.z();
    Eigen::Matrix<double, 2, 3> J;
    J << focal * iz, 0, focal * p.x() * iz * iz,  //
        0, -focal * iz, -focal * p.y() * iz * iz;
    return J;
}

}  // namespace fd
