#include "support/test_rigs.h"

#include <gtest/gtest.h>

#include <cmath>

#include <facedrive/toolkit/demo_basis.h>
#include <facedrive/toolkit/procedural_mesh.h>

namespace fd::test {

Rig buildRig(const Mesh& mesh, const std::vector<FeaturePoint>& features, const RigOptions& options, const BlendshapeSet* basis) {
    auto rig = Rig::build(mesh, features, options, basis);
    EXPECT_TRUE(rig.ok()) << (rig.ok() ? "" : rig.error().message);
    return rig.ok() ? std::move(rig).value() : Rig{};
}

RigRuntime buildRuntime(const Mesh& mesh, const std::vector<FeaturePoint>& features, const RigOptions& options, const BlendshapeSet* basis) {
    return std::move(buildRig(mesh, features, options, basis).runtime);
}

BlendshapeSet smoothBasis(const Mesh& mesh, int shapes) { return toolkit::makeDemoBasis(mesh, shapes, 0.35); }  // never cut: 3 radii span the box

int nearestVertex(const Mesh& mesh, const Eigen::Vector3d& p) {
    Eigen::Index best;
    (mesh.vertices.rowwise() - p.transpose()).rowwise().squaredNorm().minCoeff(&best);
    return static_cast<int>(best);
}

MouthPatch makeMouthPatch() {
    MouthPatch patch;
    patch.mesh = toolkit::makeSlitGrid(40, 40, 2.0, 2.0, 20);  // slit x in [-0.5, 0.5]
    auto add = [&](const std::string& name, double x, double y) {
        patch.features.push_back({name, nearestVertex(patch.mesh, {x, y, 0})});
        return static_cast<int>(patch.features.size()) - 1;
    };
    for (int k = 0; k < 3; ++k) {
        patch.upperLipFeatures.push_back(add("UL" + std::to_string(k), -0.3 + 0.3 * k, 0.05));
        patch.lowerLipFeatures.push_back(add("LL" + std::to_string(k), -0.3 + 0.3 * k, 0.0));
    }
    add("CornerL", 0.55, 0.025 + 0.025);
    add("CornerR", -0.55, 0.025 + 0.025);
    const double ring[8][2] = {{0, 0.6}, {0, -0.6}, {0.8, 0.5}, {-0.8, 0.5}, {0.8, -0.5}, {-0.8, -0.5}, {0.9, 0}, {-0.9, 0}};
    for (int k = 0; k < 8; ++k) add("Skin" + std::to_string(k), ring[k][0], ring[k][1]);
    for (int v = 0; v < patch.mesh.vertexCount(); ++v) {
        const Eigen::Vector3d p = patch.mesh.vertices.row(v);
        if (std::abs(p.y()) < 1e-9 && std::abs(p.x()) < 0.45) patch.lowerLipVertices.push_back(v);
    }
    return patch;
}

Mesh makeCurvedPatch(int n) {
    Mesh mesh = toolkit::makeGrid(n, n, 2.0, 2.0);
    for (int v = 0; v < mesh.vertexCount(); ++v) mesh.vertices(v, 2) = 0.2 * std::sin(mesh.vertices(v, 0)) * std::cos(mesh.vertices(v, 1));
    return mesh;
}

std::vector<FeaturePoint> scatteredFeatures(const Mesh& mesh, int count) {
    std::vector<FeaturePoint> features;
    for (int k = 0; k < count; ++k) {
        // A deterministic spread over the patch (golden-angle spiral).
        const double r = 0.9 * std::sqrt((k + 0.5) / count), a = 2.399963 * k;
        features.push_back({"F" + std::to_string(k), nearestVertex(mesh, {r * std::cos(a), r * std::sin(a), 0})});
    }
    return features;
}

}  // namespace fd::test
