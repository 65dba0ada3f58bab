#include <facedrive/io/precompute_settings.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <facedrive/core/quoted_text.h>
#include <facedrive/core/text_parse.h>

namespace fd {
namespace {

bool uses(const std::vector<DeformationMethod>& methods, DeformationMethod m) { return std::find(methods.begin(), methods.end(), m) != methods.end(); }

Result<void> checkOneOf(const std::string& field, const std::string& value, std::initializer_list<const char*> names) {
    std::string list;
    for (const char* name : names) {
        if (value == name) return {};
        list += std::string(list.empty() ? "" : " or ") + name;
    }
    return makeOptionError(ErrorCode::InvalidInput, field, quote(value) + " is not a choice of " + field + " (" + list + ")");
}

}  // namespace

Result<void> checkPrecomputeSettings(const PrecomputeSettings& s) {
    if (auto ok = checkOneOf("geodesics", s.geodesics, {"marching", "heat"}); !ok) return ok;
    if (auto ok = checkOneOf("pbwWeights", s.pbwWeights, {"cos", "sin"}); !ok) return ok;
    if (auto ok = checkOneOf("grbfKernel", s.grbfKernel, {"multiquadric", "inverse-multiquadric"}); !ok) return ok;
    if (!(s.biharmonicLength >= 0) || !std::isfinite(s.biharmonicLength))
        return makeOptionError(ErrorCode::InvalidInput, "biharmonicLength", "the screening length must be a finite length >= 0 (0: automatic)");
    if (s.coarseVertices != 0 && s.coarseVertices < kMinimumCoarseVertices)
        return makeOptionError(ErrorCode::InvalidInput, "coarseVertices",
                               "a simplified copy needs at least " + std::to_string(kMinimumCoarseVertices) + " vertices (0: always at full resolution)");
    return {};
}

std::vector<DeformationMethod> everyMethodButGrbf() {
    std::vector<DeformationMethod> methods;
    for (DeformationMethod m : kAllMethods)
        if (m != DeformationMethod::Grbf) methods.push_back(m);
    return methods;
}

RigOptions rigOptions(const PrecomputeSettings& s, const std::vector<DeformationMethod>& methods) {
    RigOptions o;
    o.geodesics.method = s.geodesics == "heat" ? GeodesicMethod::Heat : GeodesicMethod::Marching;
    o.pbw.reading = s.pbwWeights == "sin" ? PbwWeightReading::Sin : PbwWeightReading::Cos;
    o.grbfKernel = s.grbfKernel == "inverse-multiquadric" ? RadialKernel::InverseMultiquadric : RadialKernel::Multiquadric;
    o.biharmonic.screeningLength = s.biharmonicLength;
    o.coarseVertices = s.coarseVertices;
    o.buildGrbf = uses(methods, DeformationMethod::Grbf);
    o.buildBiharmonic = uses(methods, DeformationMethod::Biharmonic) || uses(methods, DeformationMethod::Blendshapes);  // the blendshapes' residual
    return o;
}

std::string precomputeText(const PrecomputeSettings& s, const std::vector<DeformationMethod>& methods, const Rig& rig) {
    std::string text = "geodesics " + s.geodesics + ", pbw-weights " + s.pbwWeights;
    if (uses(methods, DeformationMethod::Grbf)) text += ", grbf-kernel " + s.grbfKernel;
    if (rig.biharmonicScreeningLength) {
        char length[32];
        std::snprintf(length, sizeof length, "%.6g", *rig.biharmonicScreeningLength);
        text += std::string(", biharmonic-length ") + length + (s.biharmonicLength > 0 ? "" : " (automatic)");
    }
    text += ", coarse-vertices " + std::to_string(s.coarseVertices);
    if (rig.timings.solvedPoints < rig.surfacePoints.pointCount())
        text += " (solved on " + std::to_string(rig.timings.solvedPoints) + " of " + std::to_string(rig.surfacePoints.pointCount()) + " points)";
    text += "; methods";
    for (DeformationMethod m : methods) text += std::string(" ") + methodName(m);
    return text;
}

Result<std::vector<DeformationMethod>> parseMethodList(const std::string& text) {
    if (text == "all") return std::vector<DeformationMethod>(std::begin(kAllMethods), std::end(kAllMethods));
    std::vector<DeformationMethod> methods;
    for (auto field : splitFields(text, ',')) {
        auto m = parseMethod(trim(field));
        if (!m)
            return makeOptionError(ErrorCode::InvalidInput, "method",
                                   quote(field) + " is not a method (hybrid, pbw, rbf, grbf, biharmonic, blendshapes, blendshapes-only or all)");
        methods.push_back(*m);
    }
    return methods;
}

}  // namespace fd
