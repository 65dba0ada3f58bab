#pragma once
/// \file pinhole_camera.h
/// The camera a video was taken with, as the landmark lifting sees it: a pinhole with
/// square pixels and its principal point at the image centre. Camera space is the preview
/// renderer's view space: +X right, +Y up, the camera looking down -Z; pixels count from
/// the top-left corner, y down.

#include <Eigen/Core>

namespace fd {

/// The vertical field of view facedrive assumes of a webcam when nobody says (degrees):
/// 45, a 16:9 webcam of 78 degrees diagonally (the common one) and most phones' front cameras.
inline constexpr double kDefaultWebcamFovDegrees = 45.0;

struct PinholeCamera {
    double focal = 1.0;     ///< pixels
    double cx = 0, cy = 0;  ///< principal point, pixels

    /// A camera of vertical field of view `fovDegrees` for a width x height image.
    static PinholeCamera fromFov(double fovDegrees, int width, int height);
    /// The pixel of camera-space point `p` (in front of the camera: p.z() < 0).
    Eigen::Vector2d project(const Eigen::Vector3d& p) const { return {cx + focal * p.x() / -p.z(), cy - focal * p.y() / -p.z()}; }
    /// The camera-space point at depth `z` (< 0) seen at `pixel`.
    Eigen::Vector3d backProject(const Eigen::Vector2d& pixel, double z) const { return {(pixel.x() - cx) * -z / focal, -(pixel.y() - cy) * -z / focal, z}; }
    /// d project / d p at `p`: 2 x 3.
    Eigen::Matrix<double, 2, 3> jacobian(const Eigen::Vector3d& p) const;
};

}  // namespace fd
