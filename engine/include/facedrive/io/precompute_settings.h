#pragma once
/// \file precompute_settings.h
/// The precompute's readings by name, as the tools take them and a baked rig records
/// them: which geodesics, which PBW weight reading, which GRBF kernel, the biharmonic
/// screening length.
#include <optional>
#include <string>
#include <vector>

#include <facedrive/core/result.h>
#include <facedrive/precompute/rig.h>
#include <facedrive/runtime/deformation_method.h>

namespace fd {

struct PrecomputeSettings {
    std::string geodesics = "marching";           ///< marching (exact unfolding) or heat
    std::string pbwWeights = "cos";               ///< cos or sin (the paper's literal reading)
    std::string grbfKernel = "multiquadric";      ///< multiquadric or inverse-multiquadric
    double biharmonicLength = 0.0;                ///< screening length in rig units; 0: automatic
    int coarseVertices = kDefaultCoarseVertices;  ///< solve denser surfaces on a copy this size; 0: never
};

/// Checks every setting's value; an error names the field (Error::option).
Result<void> checkPrecomputeSettings(const PrecomputeSettings& settings);

/// The rig options `settings` select (checked); the tables only some methods need are
/// built when one of `methods` needs them.
RigOptions rigOptions(const PrecomputeSettings& settings, const std::vector<DeformationMethod>& methods);

/// The settings as a baked rig records them, with what `rig` made of the automatic ones:
/// "geodesics marching, pbw-weights cos, biharmonic-length 1.2 (automatic), coarse-vertices
/// 120000 (solved on 120000 of 995804 points); methods hybrid biharmonic".
std::string precomputeText(const PrecomputeSettings& settings, const std::vector<DeformationMethod>& methods, const Rig& rig);

/// Every method but GRBF (whose dense #V x n table only that baseline reads): what an
/// embedder's load builds when nobody says (the C interface, facedrive-qt).
std::vector<DeformationMethod> everyMethodButGrbf();

/// "all" or method names, comma-separated (option `method` in errors).
Result<std::vector<DeformationMethod>> parseMethodList(const std::string& text);

}  // namespace fd
