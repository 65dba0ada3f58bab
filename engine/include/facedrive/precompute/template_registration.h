#pragma once
/// \file template_registration.h
/// A template face registered onto another head: optimal-step non-rigid ICP (Amberg,
/// Romdhani, Vetter 2007). Each template vertex carries an affine transform; closest
/// points on the head pull the vertices that face it, a stiffness term keeps neighbouring
/// transforms alike, and the stiffness is lowered step by step so the template first
/// moves as a whole and then follows the head's shape. Landmarks pin chosen vertices.
#include <utility>
#include <vector>

#include <Eigen/Core>

#include <facedrive/core/result.h>
#include <facedrive/mesh/surface_query.h>
#include <facedrive/runtime/mesh.h>

namespace fd {

struct RegistrationOptions {
    /// Stiffness steps, stiffest first (the mesh normalised to a unit bounding-box diagonal).
    std::vector<double> stiffness = {50, 20, 10, 5, 2.5, 1.2};
    int iterations = 3;                 ///< closest-point rounds per stiffness step
    double maxNormalAngleDegrees = 60;  ///< a pair whose normals disagree more does not pull
    double trim = 3.0;                  ///< a pair farther than this many times the median distance does not pull
    double landmarkWeight = 10.0;
    /// Template vertex (file index) -> the head point it must reach (head units).
    std::vector<std::pair<int, Eigen::Vector3d>> landmarks;
};

struct Registration {
    Eigen::MatrixX3d vertices;  ///< the template's file vertices, registered onto the head
    Eigen::VectorXd distance;   ///< per template file vertex: its distance from the head's surface
    std::vector<bool> pulled;   ///< per template file vertex: a closest-point pair pulled it in the last round
};

/// Registers `templateMesh` (already placed on the head by a similarity, in head units)
/// onto the surface of `head`. Errors: a template that reaches none of the head.
Result<Registration> registerTemplate(const Mesh& templateMesh, const SurfaceQuery& head, const RegistrationOptions& options = {});

}  // namespace fd
