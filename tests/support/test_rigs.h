#pragma once
// Small rigs on procedural meshes shared by the deformation tests.
#include <string>
#include <vector>

#include <facedrive/precompute/rig.h>
#include <facedrive/runtime/mesh.h>

namespace fd::test {

/// Rig::build that fails the current test (and returns an empty rig) on error.
Rig buildRig(const Mesh& mesh, const std::vector<FeaturePoint>& features, const RigOptions& options = {}, const BlendshapeSet* basis = nullptr);

/// The runtime of buildRig's rig, the intermediates dropped.
RigRuntime buildRuntime(const Mesh& mesh, const std::vector<FeaturePoint>& features, const RigOptions& options = {}, const BlendshapeSet* basis = nullptr);

/// `shapes` smooth blendshapes of `mesh` (toolkit::makeDemoBasis, wide bumps that move
/// every vertex): a basis with an answer known everywhere, by position.
BlendshapeSet smoothBasis(const Mesh& mesh, int shapes);

/// Vertex of `mesh` nearest to p.
int nearestVertex(const Mesh& mesh, const Eigen::Vector3d& p);

/// A 2 x 2 patch (40 x 40 quads) with a mouth slit 1.0 long at y in [0, 0.05]:
/// upper-lip features UL0..UL2 on y = 0.05, lower-lip LL0..LL2 on y = 0, mouth
/// corners at the slit's ends, and a ring of 8 skin features further out.
struct MouthPatch {
    Mesh mesh;
    std::vector<FeaturePoint> features;
    std::vector<int> upperLipFeatures, lowerLipFeatures;
    std::vector<int> lowerLipVertices;  ///< the vertices along the slit's lower edge
};
MouthPatch makeMouthPatch();

/// Features at every k-th vertex of a curved grid patch (no holes), for generic tests.
std::vector<FeaturePoint> scatteredFeatures(const Mesh& mesh, int count);

/// A gently curved grid (z = 0.2 sin x cos y) of (n+1)^2 vertices.
Mesh makeCurvedPatch(int n);

}  // namespace fd::test
