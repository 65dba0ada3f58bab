// Screened biharmonic interpolation (facedrive/precompute/biharmonic_weights.h) on procedural patches.
#include <facedrive/core/missing_samples.h>
#include <facedrive/precompute/biharmonic_weights.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <facedrive/runtime/cpu_evaluator.h>
#include <facedrive/toolkit/procedural_mesh.h>
#include "support/test_rigs.h"

namespace fd {
namespace {

std::vector<int> featureVertices(const std::vector<FeaturePoint>& features) {
    std::vector<int> v;
    for (const auto& f : features) v.push_back(f.vertex);
    return v;
}

BiharmonicWeights computeOrFail(const Mesh& mesh, const std::vector<int>& features, double length) {
    auto w = BiharmonicWeights::compute(mesh, features, BiharmonicOptions{length});
    EXPECT_TRUE(w.ok()) << (w.ok() ? "" : w.error().message);
    return std::move(w).value();
}

/// Displacement of vertex p from the table (the CPU evaluator's sum).
Eigen::Vector3d interpolate(const BiharmonicWeights& w, int p, const Eigen::MatrixX3d& values) {
    Eigen::Vector3d u = Eigen::Vector3d::Zero();
    for (int k = 0; k < kBiharmonicWeightsPerVertex; ++k) {
        const size_t slot = static_cast<size_t>(p) * kBiharmonicWeightsPerVertex + k;
        u += w.weight()[slot] * values.row(w.feature()[slot]).transpose();
    }
    return u;
}

TEST(BiharmonicWeights, UnscreenedWeightsSumToOneSoTranslationsAreExact) {
    const Mesh mesh = test::makeCurvedPatch(24);
    const auto features = featureVertices(test::scatteredFeatures(mesh, 14));  // <= K: no truncation
    const BiharmonicWeights w = computeOrFail(mesh, features, std::numeric_limits<double>::infinity());
    for (int p = 0; p < mesh.vertexCount(); ++p) {
        double sum = 0;
        for (int k = 0; k < kBiharmonicWeightsPerVertex; ++k) sum += w.weight()[static_cast<size_t>(p) * kBiharmonicWeightsPerVertex + k];
        ASSERT_NEAR(sum, 1.0, 1e-9) << "vertex " << p;
    }
}

TEST(BiharmonicWeights, FeatureVerticesCarryTheirOwnValue) {
    const Mesh mesh = test::makeCurvedPatch(24);
    const auto features = featureVertices(test::scatteredFeatures(mesh, 30));  // > K: truncation does not touch them
    const BiharmonicWeights w = computeOrFail(mesh, features, 0.0);
    const Eigen::MatrixX3d values = Eigen::MatrixX3d::Random(30, 3);
    for (int i = 0; i < 30; ++i) EXPECT_LT((interpolate(w, features[i], values) - values.row(i).transpose()).norm(), 1e-12);
}

TEST(BiharmonicWeights, ScreeningFadesMotionAwayFromTheFeatures) {
    // One moving feature near a corner of a flat 4 x 4 sheet, screening length 0.2.
    const Mesh mesh = toolkit::makeGrid(60, 60, 4.0, 4.0);
    const int moving = test::nearestVertex(mesh, {-1.5, -1.5, 0});
    const int still = test::nearestVertex(mesh, {1.5, 1.5, 0});
    const BiharmonicWeights w = computeOrFail(mesh, {moving, still}, 0.2);
    const Eigen::MatrixX3d values = (Eigen::MatrixX3d(2, 3) << 0, 0, 1, 0, 0, 0).finished();
    const double near = interpolate(w, test::nearestVertex(mesh, {-1.45, -1.5, 0}), values).z();
    const double far = interpolate(w, test::nearestVertex(mesh, {0.0, 0.0, 0}), values).z();  // 10 lengths away
    EXPECT_GT(near, 0.5);
    EXPECT_LT(std::abs(far), 1e-3);
    // Unscreened, the same sheet carries the motion across: the screening is what fades it.
    const BiharmonicWeights unscreened = computeOrFail(mesh, {moving, still}, std::numeric_limits<double>::infinity());
    EXPECT_GT(interpolate(unscreened, test::nearestVertex(mesh, {0.0, 0.0, 0}), values).z(), 0.2);
}

TEST(BiharmonicWeights, CompletionEqualsARigWithoutTheMissingFeatures) {
    const Mesh mesh = test::makeCurvedPatch(24);
    const auto all = featureVertices(test::scatteredFeatures(mesh, 12));
    const BiharmonicWeights full = computeOrFail(mesh, all, 0.5);
    std::vector<bool> present(12, true);
    present[3] = present[8] = false;
    std::vector<int> kept;
    Eigen::MatrixX3d values = Eigen::MatrixX3d::Random(12, 3), keptValues(10, 3);
    for (int i = 0; i < 12; ++i)
        if (present[i]) keptValues.row(static_cast<Eigen::Index>(kept.size())) = values.row(i), kept.push_back(all[i]);
    values.row(3).setConstant(std::numeric_limits<double>::quiet_NaN());  // missing samples are not read
    values.row(8).setConstant(std::numeric_limits<double>::quiet_NaN());
    const BiharmonicWeights reduced = computeOrFail(mesh, kept, 0.5);
    auto completed = full.complete(values);
    ASSERT_TRUE(completed.ok()) << completed.error().message;
    ASSERT_TRUE(completed->allFinite());
    for (int p = 0; p < mesh.vertexCount(); ++p)
        ASSERT_LT((interpolate(full, p, *completed) - interpolate(reduced, p, keptValues)).norm(), 1e-9) << "vertex " << p;
}

TEST(BiharmonicWeights, AllMissingIsRest) {
    const Mesh mesh = test::makeCurvedPatch(10);
    const BiharmonicWeights w = computeOrFail(mesh, featureVertices(test::scatteredFeatures(mesh, 5)), 0.0);
    auto completed = w.complete(Eigen::MatrixX3d::Constant(5, 3, kMissing));
    ASSERT_TRUE(completed.ok());
    EXPECT_EQ(completed->norm(), 0.0);
}

TEST(BiharmonicWeights, UnscreenedComponentWithoutFeaturesIsAnError) {
    Mesh a = toolkit::makeGrid(6, 6, 1.0, 1.0), mesh;
    mesh.vertices.resize(2 * a.vertexCount(), 3);
    mesh.vertices << a.vertices, a.vertices.rowwise() + Eigen::RowVector3d(3, 0, 0);
    mesh.triangles.resize(2 * a.triangleCount(), 3);
    mesh.triangles << a.triangles, a.triangles.array() + a.vertexCount();
    auto w = BiharmonicWeights::compute(mesh, {0, 5}, BiharmonicOptions{std::numeric_limits<double>::infinity()});
    ASSERT_FALSE(w.ok());
    EXPECT_NE(w.error().message.find("has no feature points"), std::string::npos) << w.error().message;
    EXPECT_TRUE(BiharmonicWeights::compute(mesh, {0, 5}, BiharmonicOptions{0.3}).ok());  // screened: the far sheet stays at rest
    auto single = BiharmonicWeights::compute(mesh, {0}, BiharmonicOptions{});            // one feature: the automatic length is still finite
    ASSERT_TRUE(single.ok()) << single.error().message;
    EXPECT_TRUE(std::isfinite(single->screeningLength()));
}

}  // namespace
}  // namespace fd
