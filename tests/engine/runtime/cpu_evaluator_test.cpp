// The CPU evaluator: interpolation at features, rest pose, blend limits, lips, compact tables.
#include <facedrive/core/missing_samples.h>
#include <facedrive/runtime/cpu_evaluator.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include <facedrive/toolkit/demo_face.h>
#include "support/test_rigs.h"

namespace fd {
namespace {

using test::makeCurvedPatch;
using test::scatteredFeatures;

using test::buildRuntime;

Eigen::MatrixX3d randomMotion(int n, double scale, unsigned seed) {
    std::srand(seed);
    return scale * Eigen::MatrixX3d::Random(n, 3);
}

std::vector<float> evaluate(const RigRuntime& rig, const Eigen::MatrixX3d& positions, DeformationMethod method, double alpha = 0.5) {
    auto frame = prepareFrame(rig, positions, method, alpha);
    EXPECT_TRUE(frame.ok());
    std::vector<float> out(static_cast<size_t>(rig.mesh.vertexCount()) * 3);
    evaluateOnCpu(rig.tables, *frame, out.data());
    return out;
}

class EveryMethod : public ::testing::TestWithParam<DeformationMethod> {};

TEST_P(EveryMethod, FeatureVerticesFollowTheirFeatures) {
    const Mesh mesh = makeCurvedPatch(30);
    const RigRuntime rig = buildRuntime(mesh, scatteredFeatures(mesh, 25));
    const Eigen::MatrixX3d target = rig.featureRest + randomMotion(rig.featureCount(), 0.05, 7);
    const std::vector<float> out = evaluate(rig, target, GetParam());
    for (int i = 0; i < rig.featureCount(); ++i)
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(out[3 * rig.features[i].vertex + c], target(i, c), 2e-5) << rig.features[i].name;
}

TEST_P(EveryMethod, ZeroDisplacementGivesTheRestPose) {
    const Mesh mesh = makeCurvedPatch(20);
    const RigRuntime rig = buildRuntime(mesh, scatteredFeatures(mesh, 12));
    const std::vector<float> out = evaluate(rig, rig.featureRest, GetParam());
    for (size_t k = 0; k < out.size(); ++k) ASSERT_NEAR(out[k], rig.tables.restPositions[k], 1e-6) << "float " << k;
}

INSTANTIATE_TEST_SUITE_P(Methods, EveryMethod,
                         ::testing::Values(DeformationMethod::Hybrid, DeformationMethod::Pbw, DeformationMethod::Rbf, DeformationMethod::Grbf,
                                           DeformationMethod::Biharmonic),
                         [](const auto& info) { return std::string(methodName(info.param)); });

TEST(CpuEvaluator, AlphaOneIsPbwAndAlphaZeroIsRbf) {
    const Mesh mesh = makeCurvedPatch(24);
    const RigRuntime rig = buildRuntime(mesh, scatteredFeatures(mesh, 16));
    const Eigen::MatrixX3d target = rig.featureRest + randomMotion(rig.featureCount(), 0.05, 3);
    const auto pbw = evaluate(rig, target, DeformationMethod::Pbw), rbf = evaluate(rig, target, DeformationMethod::Rbf);
    const auto one = evaluate(rig, target, DeformationMethod::Hybrid, 1.0), zero = evaluate(rig, target, DeformationMethod::Hybrid, 0.0);
    const auto half = evaluate(rig, target, DeformationMethod::Hybrid, 0.5);
    double differs = 0;
    for (size_t k = 0; k < pbw.size(); ++k) {
        EXPECT_NEAR(one[k], pbw[k], 1e-6);
        EXPECT_NEAR(zero[k], rbf[k], 1e-6);
        EXPECT_NEAR(half[k], 0.5f * (pbw[k] + rbf[k]), 1e-5);
        differs = std::max(differs, double(std::abs(pbw[k] - rbf[k])));
    }
    EXPECT_GT(differs, 1e-3);  // the two methods really differ, so the checks above mean something
}

TEST(CpuEvaluator, UpperLipMotionStaysOffTheLowerLipUnderPbw) {
    const auto patch = test::makeMouthPatch();
    const RigRuntime rig = buildRuntime(patch.mesh, patch.features);
    const double lift = 0.1;
    Eigen::MatrixX3d target = rig.featureRest;
    for (int i : patch.upperLipFeatures) target(i, 1) += lift;
    const auto pbw = evaluate(rig, target, DeformationMethod::Pbw), rbf = evaluate(rig, target, DeformationMethod::Rbf);
    double pbwMax = 0, rbfMax = 0;
    for (int v : patch.lowerLipVertices) {
        const Eigen::Vector3d rest = patch.mesh.vertices.row(v);
        pbwMax = std::max(pbwMax, (Eigen::Vector3d(pbw[3 * v], pbw[3 * v + 1], pbw[3 * v + 2]) - rest).norm());
        rbfMax = std::max(rbfMax, (Eigen::Vector3d(rbf[3 * v], rbf[3 * v + 1], rbf[3 * v + 2]) - rest).norm());
    }
    ASSERT_GT(patch.lowerLipVertices.size(), 10u);
    EXPECT_LT(pbwMax, 0.01 * lift);  // geodesic cells keep the lips apart
    EXPECT_GT(rbfMax, 0.1 * lift);   // Euclidean RBF drags the lower lip along
}

TEST(CpuEvaluator, NormalsAreUnitAndFaceThePatchNormal) {
    const Mesh mesh = makeCurvedPatch(10);
    const RigRuntime rig = buildRuntime(mesh, scatteredFeatures(mesh, 6));
    auto frame = prepareFrame(rig, rig.featureRest, DeformationMethod::Hybrid, 0.5);
    ASSERT_TRUE(frame.ok());
    std::vector<float> positions(static_cast<size_t>(mesh.vertexCount()) * 3), normals(positions.size());
    evaluateOnCpu(rig.tables, *frame, positions.data(), normals.data());
    for (int v = 0; v < mesh.vertexCount(); ++v) {
        const Eigen::Vector3f n(normals[3 * v], normals[3 * v + 1], normals[3 * v + 2]);
        EXPECT_NEAR(n.norm(), 1.0f, 1e-5);
        EXPECT_GT(n.z(), 0.9f);  // the grid is counter-clockwise seen from +z
    }
}

TEST(CpuEvaluator, MissingFeatureTakesNoPart) {
    const Mesh mesh = makeCurvedPatch(20);
    const RigRuntime rig = buildRuntime(mesh, scatteredFeatures(mesh, 12));
    Eigen::MatrixX3d target = rig.featureRest;
    target.row(0).setConstant(kMissing);
    for (DeformationMethod m : {DeformationMethod::Pbw, DeformationMethod::Rbf, DeformationMethod::Hybrid}) {
        auto frame = prepareFrame(rig, target, m, 0.5);
        ASSERT_TRUE(frame.ok());
        std::vector<float> out(static_cast<size_t>(mesh.vertexCount()) * 3);
        evaluateOnCpu(rig.tables, *frame, out.data());
        for (size_t k = 0; k < out.size(); ++k) ASSERT_NEAR(out[k], rig.tables.restPositions[k], 1e-6) << methodName(m);
    }
}

}  // namespace
}  // namespace fd

namespace fd {
namespace {

// Compact biharmonic tables: each weight is off by at most half a step, so each coordinate
// of a vertex by at most 16 half-steps times the largest displacement.
TEST(CompactBiharmonic, StaysWithinItsQuantizationBoundAndHalvesTheTable) {
    const toolkit::DemoFace face = toolkit::makeDemoFace(30);
    const RigRuntime full = buildRuntime(face.mesh, face.features);
    RigRuntime compact = full;
    ASSERT_TRUE(compactBiharmonicTables(compact.tables).ok());
    const int nv = face.mesh.vertexCount();
    EXPECT_EQ(compact.tables.biharmonicCompact.size() * sizeof(uint32_t), 64u * nv);  // 64 bytes per vertex, against 128
    EXPECT_EQ((full.tables.biharmonicFeature.size() + full.tables.biharmonicWeight.size()) * 4, 128u * nv);
    Eigen::MatrixX3d target = full.featureRest + 0.8 * Eigen::MatrixX3d::Random(full.featureCount(), 3);
    target.row(4).setConstant(kMissing);
    auto frame = prepareFrame(full, target, DeformationMethod::Biharmonic, 0.5);
    ASSERT_TRUE(frame.ok());
    std::vector<float> a(3 * nv), b(3 * nv);
    evaluateOnCpu(full.tables, *frame, a.data());
    evaluateOnCpu(compact.tables, *frame, b.data());
    float largest = 0;
    for (float s : frame->displacement) largest = std::max(largest, std::abs(s));
    const double bound = kBiharmonicWeightsPerVertex * 0.5 * compact.tables.biharmonicWeightScale * largest + 1e-5;
    double worst = 0;
    for (int i = 0; i < 3 * nv; ++i) worst = std::max(worst, std::abs(double(a[i]) - b[i]));
    EXPECT_LE(worst, bound);
    EXPECT_GT(worst, 0.0);  // it is a different table
}

TEST(CompactBiharmonic, NeedsTheTablesAnd16BitFeatureIndices) {
    const Mesh mesh = makeCurvedPatch(8);
    RigOptions options;
    options.buildBiharmonic = false;
    RigRuntime bare = buildRuntime(mesh, scatteredFeatures(mesh, 5), options);
    EXPECT_FALSE(compactBiharmonicTables(bare.tables).ok());
    RigTables many;
    many.featureCount = 70000;
    many.biharmonicWeight.assign(kBiharmonicWeightsPerVertex, 0.5f);
    many.biharmonicFeature.assign(kBiharmonicWeightsPerVertex, 0);
    auto refused = compactBiharmonicTables(many);
    ASSERT_FALSE(refused.ok());
    EXPECT_NE(refused.error().message.find("70000 features do not fit 16-bit indices"), std::string::npos) << refused.error().message;
}

// A batch of faces (every method, mixed sizes and feature counts, one face without normals,
// one rig shared by two faces) computes what each face's own evaluation computes, to the bit.
TEST(CpuBatch, EqualsEachFacesOwnEvaluationBitForBit) {
    const Mesh small = makeCurvedPatch(9), large = makeCurvedPatch(31);
    const toolkit::DemoFace face = toolkit::makeDemoFace(30);
    const std::vector<RigRuntime> rigs = {buildRuntime(small, scatteredFeatures(small, 5)), buildRuntime(large, scatteredFeatures(large, 17)),
                                          buildRuntime(face.mesh, face.features)};
    const DeformationMethod methods[] = {DeformationMethod::Hybrid, DeformationMethod::Pbw,        DeformationMethod::Rbf,
                                         DeformationMethod::Grbf,   DeformationMethod::Biharmonic, DeformationMethod::Hybrid};
    std::vector<Eigen::MatrixX3d> targets;
    std::vector<FrameRequest> requests;
    for (size_t i = 0; i < std::size(methods); ++i) {
        const RigRuntime& rig = rigs[i % rigs.size()];
        targets.push_back(rig.featureRest + randomMotion(rig.featureCount(), 0.03, static_cast<unsigned>(i + 1)));
        if (i == 4) targets.back().row(1).setConstant(kMissing);
    }
    for (size_t i = 0; i < targets.size(); ++i) requests.push_back({&rigs[i % rigs.size()], &targets[i], methods[i], 0.4});
    std::vector<FrameParams> frames;
    ASSERT_TRUE(prepareFrames(requests, frames).ok());
    ASSERT_EQ(frames.size(), requests.size());
    std::vector<std::vector<float>> positions(frames.size()), normals(frames.size());
    std::vector<CpuBatchFace> batch;
    for (size_t i = 0; i < frames.size(); ++i) {
        const RigRuntime& rig = rigs[i % rigs.size()];
        positions[i].assign(3 * static_cast<size_t>(rig.mesh.vertexCount()), 0.f);
        normals[i].assign(positions[i].size(), 0.f);
        batch.push_back({&rig.tables, &frames[i], positions[i].data(), i == 1 ? nullptr : normals[i].data()});
    }
    evaluateBatchOnCpu(batch);
    for (size_t i = 0; i < frames.size(); ++i) {
        SCOPED_TRACE("face " + std::to_string(i) + ", " + methodName(methods[i]));
        const RigRuntime& rig = rigs[i % rigs.size()];
        auto alone = prepareFrame(rig, targets[i], methods[i], 0.4);
        ASSERT_TRUE(alone.ok());
        EXPECT_EQ(alone->globalCoeff, frames[i].globalCoeff);
        EXPECT_EQ(alone->displacement, frames[i].displacement);
        std::vector<float> p(positions[i].size()), n(positions[i].size());
        evaluateOnCpu(rig.tables, *alone, p.data(), n.data());
        EXPECT_EQ(p, positions[i]);
        if (i != 1) EXPECT_EQ(n, normals[i]);
        else EXPECT_TRUE(std::all_of(normals[i].begin(), normals[i].end(), [](float x) { return x == 0.f; }));
    }
}

TEST(CpuBatch, PrepareFramesNamesTheFaceThatFails) {
    const Mesh mesh = makeCurvedPatch(9);
    const RigRuntime rig = buildRuntime(mesh, scatteredFeatures(mesh, 5));
    Eigen::MatrixX3d good = rig.featureRest, bad = rig.featureRest;
    bad(2, 1) = std::numeric_limits<double>::infinity();
    std::vector<FrameParams> frames;
    auto result = prepareFrames({{&rig, &good, DeformationMethod::Rbf, 0.5}, {&rig, &bad, DeformationMethod::Rbf, 0.5}}, frames);
    ASSERT_FALSE(result.ok());
    EXPECT_NE(result.error().message.find("face 1: "), std::string::npos) << result.error().message;
    EXPECT_NE(result.error().message.find("infinite"), std::string::npos) << result.error().message;
}

}  // namespace
}  // namespace fd
