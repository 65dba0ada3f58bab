#include "deformation_options.h"

#include <algorithm>
#include <cstdio>

#include <facedrive/capture/rigid_markers.h>
#include <facedrive/core/quoted_text.h>
#include <facedrive/core/text_parse.h>

namespace fd::cli {

void addPrecomputeOptions(CLI::App* app, DeformationArgs& a) {
    // Each records that it was given: a baked rig's precompute cannot change.
    const auto given = [&a](const char* name) { return [&a, name](const std::string&) { a.precomputeGiven.emplace_back(name); }; };
    app->add_option("--geodesics", a.geodesics, "Geodesic solver: marching (exact unfolding, default) or heat (Crane et al. 2013)")
        ->check(CLI::IsMember({"marching", "heat"}))->capture_default_str()->each(given("--geodesics"));
    app->add_option("--pbw-weights", a.pbwWeights, "PBW weight reading: cos (default) or sin (the literal scramble)")
        ->check(CLI::IsMember({"cos", "sin"}))->capture_default_str()->each(given("--pbw-weights"));
    app->add_option("--grbf-kernel", a.grbfKernel, "GRBF kernel")->check(CLI::IsMember({"multiquadric", "inverse-multiquadric"}))->capture_default_str()
        ->each(given("--grbf-kernel"));
    app->add_option("--biharmonic-length", a.biharmonicLength,
                    "Screening length of the biharmonic method in rig units (default 0: mean distance between neighbouring features)")
        ->check(CLI::NonNegativeNumber)->capture_default_str()->each(given("--biharmonic-length"));
}

void addDeformationOptions(CLI::App* app, DeformationArgs& a) {
    addPrecomputeOptions(app, a);
    app->add_option("--retarget", a.retarget, "spatial (RBF + affine), paper (literal M = Phi W), none (capture holds target feature positions)")
        ->check(CLI::IsMember({"spatial", "paper", "none"}))->capture_default_str();
    app->add_option("--retarget-radius", a.retargetRadius, "Kernel radius: centre (per centre, neutral frame) or paper-row (per row and frame)")
        ->check(CLI::IsMember({"centre", "paper-row"}))->capture_default_str();
    app->add_option("--neutral-frame", a.neutralFrame, "Capture frame (0-based) with the neutral face")->capture_default_str();
    app->add_option("--stabilize", a.stabilize,
                    "Markers that move with the skull, A,B,C; auto: the most rigid set of the take; none: off (default: the rig's \"stabilize\" list, else auto)");
    app->add_option("--rigid-tolerance", a.rigidToleranceMm, "--stabilize auto: markers whose distances stay within this many mm are rigid together")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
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

namespace {
std::string shortNumber(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", value);
    return text;
}
}  // namespace

std::string precomputeText(const DeformationArgs& a, const std::vector<DeformationMethod>& methods, std::optional<double> biharmonicLength) {
    std::string text = "geodesics " + a.geodesics + ", pbw-weights " + a.pbwWeights;
    const auto uses = [&](DeformationMethod m) { return std::find(methods.begin(), methods.end(), m) != methods.end(); };
    if (uses(DeformationMethod::Grbf)) text += ", grbf-kernel " + a.grbfKernel;
    if (biharmonicLength) text += ", biharmonic-length " + shortNumber(*biharmonicLength) + (a.biharmonicLength > 0 ? "" : " (automatic)");
    text += "; methods";
    for (DeformationMethod m : methods) text += std::string(" ") + methodName(m);
    return text;
}

std::string captureUnits(const std::string& mocapUnitsOption, const MarkerSet& capture, const std::string& fallback) {
    return !mocapUnitsOption.empty() ? mocapUnitsOption : !capture.units.empty() ? capture.units : fallback;
}

Result<std::vector<int>> stabilizationMarkers(const DeformationArgs& a, const std::vector<std::string>& rigList, const MarkerSet& capture,
                                              const std::string& captureName, const std::string& units, StabilizationChoice& choice) {
    std::vector<std::string> names;
    if (a.stabilize == "none") {
        choice.how = "off (--stabilize none)";
        return std::vector<int>{};
    }
    if (a.stabilize.empty() && !rigList.empty()) {
        names = rigList;
        choice.how = "the rig's list";
    } else if (!a.stabilize.empty() && a.stabilize != "auto") {
        for (auto field : splitFields(a.stabilize, ',')) names.emplace_back(trim(field));
        choice.how = "--stabilize";
    }
    std::vector<int> markers;
    if (names.empty()) {  // auto
        RigidSetOptions rigid;
        rigid.tolerance = a.rigidToleranceMm * 0.001 / *metresPerUnit(units);
        auto found = findRigidMarkers(capture, rigid, captureName);
        if (!found) {
            if (a.stabilize == "auto") return found.error();
            choice.how = "off";
            choice.warning = found.error().message;
            return markers;
        }
        char how[96];
        std::snprintf(how, sizeof how, "found: distances constant within %.3g mm over the take", found->spread * *metresPerUnit(units) * 1000);
        choice.how = how;
        markers = found->markers;
    } else {
        for (const auto& name : names) {
            const int m = capture.markerIndex(name);
            if (m < 0) return makeError(ErrorCode::InvalidInput, "--stabilize: " + quote(name) + " is not a marker of " + captureName);
            markers.push_back(m);
        }
    }
    for (int m : markers) choice.labels.push_back(capture.labels[m]);
    return markers;
}

std::string stabilizationText(const StabilizationChoice& choice) {
    std::string text;
    for (const auto& label : choice.labels) text += (text.empty() ? "" : ", ") + printable(label);
    return (text.empty() ? "no markers" : text) + " (" + choice.how + ")";
}

Result<CaptureOptions> captureOptionsFrom(const DeformationArgs& a, const RigFile& rigFile, const MarkerSet& capture, const std::string& captureName,
                                          StabilizationChoice& choice) {
    CaptureOptions o;
    const std::string units = captureUnits(a.mocapUnits, capture, rigFile.units);
    o.unitScale = *metresPerUnit(units) / *metresPerUnit(rigFile.units);
    auto stabilizers = stabilizationMarkers(a, rigFile.stabilize, capture, captureName, units, choice);
    if (!stabilizers) return stabilizers.error();
    o.stabilizeMarkers = *stabilizers;
    o.maxGapFrames = a.maxGapFrames;
    o.retarget.mode = a.retarget == "none" ? RetargetMode::None : a.retarget == "paper" ? RetargetMode::Paper : RetargetMode::Spatial;
    o.retarget.radius = a.retargetRadius == "paper-row" ? RetargetRadius::PaperPerRow : RetargetRadius::PerCentre;
    o.neutralFrame = a.neutralFrame;
    return o;
}

}  // namespace fd::cli
