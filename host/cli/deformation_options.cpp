#include "deformation_options.h"

#include <algorithm>
#include <cstdio>

#include <facedrive/core/quoted_text.h>
#include <facedrive/core/text_parse.h>

namespace fd::cli {

void addPrecomputeOptions(CLI::App* app, DeformationArgs& a) {
    // Each records that it was given: a baked rig's precompute cannot change.
    const auto given = [&a](const char* name) { return [&a, name](const std::string&) { a.precomputeGiven.emplace_back(name); }; };
    optionGroup(app, help::kPrecompute);
    app->add_option("--geodesics", a.precompute.geodesics, "Geodesic solver: marching (exact unfolding, default) or heat (Crane et al. 2013)")
        ->check(CLI::IsMember({"marching", "heat"}))
        ->capture_default_str()
        ->each(given("--geodesics"));
    app->add_option("--pbw-weights", a.precompute.pbwWeights, "PBW weight reading: cos (default) or sin (the literal scramble)")
        ->check(CLI::IsMember({"cos", "sin"}))
        ->capture_default_str()
        ->each(given("--pbw-weights"));
    app->add_option("--grbf-kernel", a.precompute.grbfKernel, "GRBF kernel")
        ->check(CLI::IsMember({"multiquadric", "inverse-multiquadric"}))
        ->capture_default_str()
        ->each(given("--grbf-kernel"));
    app->add_option("--biharmonic-length", a.precompute.biharmonicLength,
                    "Screening length of the biharmonic method in rig units (default 0: mean distance between neighbouring features)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str()
        ->each(given("--biharmonic-length"));
    app->add_option("--coarse-vertices", a.precompute.coarseVertices,
                    "Solve geodesics and biharmonic weights of a denser surface on a simplified copy of this many vertices (0: always at full resolution)")
        ->capture_default_str()
        ->each(given("--coarse-vertices"));
    optionGroup(app, help::kOther);
}

void addDeformationOptions(CLI::App* app, DeformationArgs& a) {
    addPrecomputeOptions(app, a);
    optionGroup(app, help::kInput);
    app->add_option("--retarget", a.retarget, "spatial (RBF + affine), paper (literal M = Phi W), none (capture holds target feature positions)")
        ->check(CLI::IsMember({"spatial", "paper", "none"}))
        ->capture_default_str();
    app->add_option("--retarget-radius", a.retargetRadius, "Kernel radius: centre (per centre, neutral frame) or paper-row (per row and frame)")
        ->check(CLI::IsMember({"centre", "paper-row"}))
        ->capture_default_str();
    app->add_option("--neutral-frame", a.neutralFrame, "Capture frame (0-based) with the neutral face")->capture_default_str();
    app->add_option(
        "--stabilize", a.stabilize,
        "Markers that move with the skull, A,B,C; auto: the most rigid set of the take; none: off (default: the rig's \"stabilize\" list, else auto)");
    app->add_option("--rigid-tolerance", a.rigidToleranceMm, "--stabilize auto: markers whose distances stay within this many mm are rigid together")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    app->add_option("--mocap-units", a.mocapUnits, "Units of the capture (default: the file's for C3D/TRC, else the rig's)")
        ->check(CLI::IsMember({"mm", "cm", "m"}));
    app->add_option("--max-gap", a.maxGapFrames, "Fill gaps of up to this many frames; longer gaps leave the feature out of those frames")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    optionGroup(app, help::kBlendshapes);
    const auto given = [&a](const std::string&) { a.regularisersGiven = true; };
    app->add_option("--blendshape-l2", a.blendshapes.l2,
                    "Blendshape weights: ridge strength (a fraction of the basis's scale); default: this times 0, 0.1, 1 or 10, chosen per take by leaving "
                    "markers out")
        ->check(CLI::NonNegativeNumber)
        ->each(given)
        ->capture_default_str();
    app->add_option("--blendshape-l1", a.blendshapes.l1,
                    "Blendshape weights: sparsity strength (shapes the markers do not call for stay at 0); default: chosen per take with --blendshape-l2")
        ->check(CLI::NonNegativeNumber)
        ->each(given)
        ->capture_default_str();
    app->add_option("--blendshape-temporal", a.blendshapes.temporal, "Blendshape weights: pull towards the previous frame's")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    app->add_option("--blendshape-symmetry", a.blendshapes.symmetry, "Blendshape weights: pull of _L/_R pairs towards each other")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    app->add_option("--blendshape-strength", a.blendshapeStrength,
                    "blendshapes: the prior's strength, 0 (biharmonic alone) to 1 (the shapes as solved); default: chosen per take by leaving markers out, "
                    "1 live")
        ->check(CLI::Range(0.0, 1.0));
    app->add_option("--blendshape-solver", a.blendshapeSolver, "Blendshape weights' solver: active-set (exact) or gauss-seidel (projected)")
        ->check(CLI::IsMember({"active-set", "gauss-seidel"}))
        ->capture_default_str();
    optionGroup(app, help::kCleaning);
    addCleaningOptions(app, a.clean);
    optionGroup(app, help::kOther);
}

void addVideoOptions(CLI::App* app, DeformationArgs& a, bool headOut) {
    optionGroup(app, help::kVideo);
    app->add_option("--fov", a.fovDegrees,
                    "A video's camera: vertical field of view in degrees (default: the landmark file's, else 45, a webcam's; facedrive's renders: 28.65)")
        ->check(CLI::Range(1.0, 170.0));
    app->add_option("--jaw-line", a.contour, "A video's jaw-line landmarks: exclude (they slide over the skin as the head turns) or fixed (on their vertices)")
        ->check(CLI::IsMember({"exclude", "fixed"}))
        ->capture_default_str();
    if (headOut) app->add_option("--head-out", a.headOut, "A video's head motion from the neutral frame (yaw, pitch, roll, translation per frame) as CSV");
    optionGroup(app, help::kOther);
}

std::vector<std::string> methodNames() {
    std::vector<std::string> names;
    for (DeformationMethod m : kAllMethods) names.emplace_back(methodName(m));
    return names;
}

MethodChoice methodChoice(const std::string& name) { return {name.empty() ? std::nullopt : parseMethod(name)}; }

CapturePlanOptions capturePlanOptions(const DeformationArgs& a) {
    CapturePlanOptions o;
    o.captureUnits = a.mocapUnits;
    o.neutralFrame = a.neutralFrame;
    o.maxGapFrames = a.maxGapFrames;
    o.clean = cleaningOptions(a.clean);
    o.stabilize = parseStabilization(a.stabilize, a.rigidToleranceMm * 0.001);
    o.retarget.mode = *parseRetargetMode(a.retarget);  // the option's check allows no other
    o.retarget.radius = *parseRetargetRadius(a.retargetRadius);
    o.solve.blendshapes = a.blendshapes;
    if (a.blendshapeStrength >= 0) o.blendStrength = a.blendshapeStrength;
    o.chooseRegularisers = !a.regularisersGiven;
    o.solve.blendshapes.solver =
        a.blendshapeSolver == "gauss-seidel" ? BlendshapeSolveOptions::Solver::ProjectedGaussSeidel : BlendshapeSolveOptions::Solver::ActiveSet;
    return o;
}

}  // namespace fd::cli
