#pragma once
/// \file rig_runtime.h
/// What the per-frame path reads of a rig, and nothing else: the evaluator tables, the
/// feature systems that turn positions into frame parameters, and the rest mesh. The
/// precompute (facedrive/precompute/rig.h) makes one; a baked rig (facedrive/runtime/baked_rig.h)
/// is one, loaded without any of the precompute's code.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <facedrive/runtime/blendshape_basis.h>
#include <facedrive/runtime/deformation_method.h>
#include <facedrive/runtime/mesh.h>
#include <facedrive/runtime/rig_tables.h>
#include <facedrive/runtime/subset_solver.h>

namespace fd {

/// A named feature point sitting on a mesh vertex (0-based index).
struct FeaturePoint {
    std::string name;
    int vertex = -1;
};

/// The most features a rig may have to run on the GPU evaluator (FD_MAX_FEATURES of
/// shaders/shared_layout.h; the Vulkan runtime checks the two agree).
inline constexpr int kMaxGpuFeatures = 512;

struct RigRuntime {
    Mesh mesh;  ///< the rest mesh, the file's vertices
    std::vector<FeaturePoint> features;
    Eigen::MatrixX3d featureRest;      ///< n x 3, m_i, seams welded (double: s_i = position - m_i)
    Eigen::MatrixXd featureGeodesics;  ///< n x n, g_ij = G(vertex(m_i), j), for retargeting
    RigTables tables;
    SubsetSolver global;                           ///< Psi_ij = psi_j(|m_i - m_j|), Euclidean multiquadric
    std::optional<SubsetSolver> grbf;              ///< psi_j(g_ij), geodesic
    std::optional<SubsetSolver> biharmonicEnergy;  ///< n x n energy of the biharmonic interpolant
    BlendshapeBasis blendshapes;                   ///< the face's own expressions (empty: none)

    int featureCount() const { return static_cast<int>(features.size()); }
    /// Index of the feature named `name`, or -1.
    int featureIndex(const std::string& name) const;
    /// Whether the tables `method` reads were built.
    bool supports(DeformationMethod method) const;
    /// What to run when nobody says: the face's own expressions where it has them
    /// (blendshapes), else kDefaultMethod.
    DeformationMethod defaultMethod() const { return blendshapes.empty() ? kDefaultMethod : DeformationMethod::Blendshapes; }
};

}  // namespace fd
