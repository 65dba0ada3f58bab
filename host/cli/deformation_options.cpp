#include "deformation_options.h"

#include <algorithm>

#include <facedrive/core/text_parse.h>

namespace fd::cli {

void addDeformationOptions(CLI::App* app, DeformationArgs& a) {
    app->add_option("--geodesics", a.geodesics, "Geodesic solver: marching (exact unfolding, default) or heat (Crane et al. 2013)")
        ->check(CLI::IsMember({"marching", "heat"}))->capture_default_str();
    app->add_option("--pbw-weights", a.pbwWeights, "PBW weight reading: cos (default) or sin (the literal scramble)")
        ->check(CLI::IsMember({"cos", "sin"}))->capture_default_str();
    app->add_option("--grbf-kernel", a.grbfKernel, "GRBF kernel")->check(CLI::IsMember({"multiquadric", "inverse-multiquadric"}))->capture_default_str();
    app->add_option("--biharmonic-length", a.biharmonicLength,
                    "Screening length of the biharmonic method in rig units (default 0: mean distance between neighbouring features)")
        ->check(CLI::NonNegativeNumber)->capture_default_str();
    app->add_option("--retarget", a.retarget, "spatial (RBF + affine), paper (literal M = Phi W), none (capture holds target feature positions)")
        ->check(CLI::IsMember({"spatial", "paper", "none"}))->capture_default_str();
    app->add_option("--retarget-radius", a.retargetRadius, "Kernel radius: centre (per centre, neutral frame) or paper-row (per row and frame)")
        ->check(CLI::IsMember({"centre", "paper-row"}))->capture_default_str();
    app->add_option("--neutral-frame", a.neutralFrame, "Capture frame (0-based) with the neutral face")->capture_default_str();
    app->add_option("--stabilize", a.stabilize, "Features on rigid skin for head stabilisation, A,B,C (default: the rig's \"stabilize\" list; none: off)");
    app->add_option("--mocap-units", a.mocapUnits, "Units of the capture (default: the file's for C3D/TRC, else the rig's)")
        ->check(CLI::IsMember({"mm", "cm", "m"}));
    app->add_option("--max-gap", a.maxGapFrames, "Fill gaps of up to this many frames; longer gaps leave the feature out of those frames")
        ->check(CLI::NonNegativeNumber)->capture_default_str();
}

std::vector<std::string> methodNames() {
    std::vector<std::string> names;
    for (DeformationMethod m : kAllMethods) names.emplace_back(methodName(m));
    return names;
}

RigOptions rigOptionsFrom(const DeformationArgs& a, const std::vector<DeformationMethod>& methods) {
    const auto uses = [&](DeformationMethod m) { return std::find(methods.begin(), methods.end(), m) != methods.end(); };
    RigOptions o;
    o.geodesics.method = a.geodesics == "heat" ? GeodesicMethod::Heat : GeodesicMethod::Marching;
    o.pbw.reading = a.pbwWeights == "sin" ? PbwWeightReading::Sin : PbwWeightReading::Cos;
    o.grbfKernel = a.grbfKernel == "inverse-multiquadric" ? RadialKernel::InverseMultiquadric : RadialKernel::Multiquadric;
    o.biharmonic.screeningLength = a.biharmonicLength;
    o.buildGrbf = uses(DeformationMethod::Grbf);
    o.buildBiharmonic = uses(DeformationMethod::Biharmonic);
    return o;
}

Result<CaptureOptions> captureOptionsFrom(const DeformationArgs& a, const Rig& rig, const RigFile& rigFile, const MarkerSet& capture) {
    CaptureOptions o;
    const std::string units = !a.mocapUnits.empty() ? a.mocapUnits : !capture.units.empty() ? capture.units : rigFile.units;
    o.unitScale = *metresPerUnit(units) / *metresPerUnit(rigFile.units);
    std::vector<std::string> names = rigFile.stabilize;
    if (a.stabilize == "none") names.clear();
    else if (!a.stabilize.empty()) {
        names.clear();
        for (auto field : splitFields(a.stabilize, ',')) names.emplace_back(trim(field));
    }
    for (const auto& name : names) {
        const int i = rig.featureIndex(name);
        if (i < 0) return makeError(ErrorCode::InvalidInput, "--stabilize: '" + name + "' is not a feature of the rig");
        o.stabilizeFeatures.push_back(i);
    }
    o.maxGapFrames = a.maxGapFrames;
    o.retarget.mode = a.retarget == "none" ? RetargetMode::None : a.retarget == "paper" ? RetargetMode::Paper : RetargetMode::Spatial;
    o.retarget.radius = a.retargetRadius == "paper-row" ? RetargetRadius::PaperPerRow : RetargetRadius::PerCentre;
    o.neutralFrame = a.neutralFrame;
    return o;
}

}  // namespace fd::cli
