// The blendshape prior's strength and regularisers, cross-validated by the take: markers
// that the face's own shapes made exactly get no regularisation (it only pulls the weights
// off), markers with noise keep some, and what the user gave is kept.
#include <facedrive/capture/blend_strength.h>

#include <gtest/gtest.h>

#include <random>

#include "support/test_rigs.h"

namespace fd {
namespace {

constexpr int kShapes = 4, kFrames = 12;

struct Take {
    RigRuntime rig;
    FeatureFrames frames;
};

/// Features on a curved patch moved by `kShapes` smooth shapes with weights in [0.1, 0.9],
/// plus Gaussian noise of `noise` (the patch's units) per axis.
Take makeTake(double noise) {
    const Mesh mesh = test::makeCurvedPatch(24);
    const BlendshapeSet basis = test::smoothBasis(mesh, kShapes);
    Take take{test::buildRuntime(mesh, test::scatteredFeatures(mesh, 40), {}, &basis), {}};
    std::mt19937 random(5);
    std::uniform_real_distribution<double> weight(0.1, 0.9);
    std::normal_distribution<double> jitter(0.0, noise > 0 ? noise : 1.0);
    const BlendshapeBasis& shapes = take.rig.blendshapes;
    for (int k = 0; k < kFrames; ++k) {
        Eigen::VectorXd w(kShapes);
        for (int s = 0; s < kShapes; ++s) w[s] = weight(random);
        const Eigen::VectorXd moved = shapes.featureDeltas * w;
        Eigen::MatrixX3d p = take.rig.featureRest;
        for (int i = 0; i < take.rig.featureCount(); ++i)
            for (int c = 0; c < 3; ++c) p(i, c) += moved[3 * i + c] + (noise > 0 ? jitter(random) : 0.0);
        take.frames.positions.push_back(p);
    }
    return take;
}

FrameSolveOptions blendshapes() {
    FrameSolveOptions solve;
    solve.method = DeformationMethod::Blendshapes;
    return solve;
}

TEST(BlendStrength, ExactMarkersGetNoRegularisationAndTheWholePrior) {
    const Take take = makeTake(0.0);
    auto chosen = chooseBlendStrength(take.rig, take.frames, blendshapes());
    ASSERT_TRUE(chosen.ok()) << chosen.error().message;
    EXPECT_EQ(chosen->regularisation, 0.0);
    EXPECT_EQ(chosen->strength, 1.0);
    EXPECT_EQ(chosen->errors.size(), std::size(kBlendStrengths) * std::size(kRegularisationScales));
    double chosenError = INFINITY, asGiven = 0;
    for (const auto& c : chosen->errors) {
        if (c.strength == 1.0 && c.regularisation == 0.0) chosenError = c.error;
        if (c.strength == 1.0 && c.regularisation == 1.0) asGiven = c.error;
    }
    EXPECT_LT(chosenError, 1e-3 * asGiven) << "the defaults' L2 and L1 pull exact weights off";
    const FrameSolveOptions applied = chosen->applied(blendshapes());
    EXPECT_EQ(applied.blendshapes.l2, 0.0);
    EXPECT_EQ(applied.blendshapes.l1, 0.0);
}

TEST(BlendStrength, WhatIsGivenIsKept) {
    const Take take = makeTake(0.0);
    BlendChoiceOptions strengthOnly;
    strengthOnly.regularisers = false;
    auto chosen = chooseBlendStrength(take.rig, take.frames, blendshapes(), strengthOnly);
    ASSERT_TRUE(chosen.ok());
    EXPECT_EQ(chosen->regularisation, 1.0);
    EXPECT_EQ(chosen->errors.size(), std::size(kBlendStrengths));
    const FrameSolveOptions applied = chosen->applied(blendshapes());
    EXPECT_EQ(applied.blendshapes.l2, BlendshapeSolveOptions{}.l2);
}

TEST(BlendStrength, NoisyMarkersKeepSomeRegularisation) {
    // Noise as large as a tenth of the shapes' motion: the unregularised weights chase it.
    const Take exact = makeTake(0.0);
    double motion = 0;
    for (const auto& p : exact.frames.positions) motion = std::max(motion, (p - exact.rig.featureRest).rowwise().norm().maxCoeff());
    const Take take = makeTake(0.1 * motion);
    auto chosen = chooseBlendStrength(take.rig, take.frames, blendshapes());
    ASSERT_TRUE(chosen.ok());
    EXPECT_GT(chosen->regularisation, 0.0);
}

}  // namespace
}  // namespace fd
