#pragma once
/// \file rig_baking.h
/// A rig file's precompute run once and written as a baked rig (.fdrig) that loads in
/// milliseconds (`facedrive bake`, Python's facedrive.bake).
#include <string>

#include <facedrive/core/result.h>
#include <facedrive/io/precompute_settings.h>
#include <facedrive/precompute/rig.h>

namespace fd {

/// What a bake did.
struct BakeReport {
    int vertices = 0, features = 0, blendshapes = 0;
    std::string precompute;  ///< the settings and methods as the file records them
    RigTimings timings;
    size_t bytes = 0;  ///< the file's size
    double writeSeconds = 0;
};

/// Bakes the rig file at `rigPath` (its mesh replaced by `meshPath` when given) with the
/// tables of `methods` ("all", or names comma-separated: parseMethodList; "all" takes
/// the blendshape methods only where the rig names a basis) into `outPath`, atomically;
/// `progress` as RigOptions::progress.
Result<BakeReport> bakeRig(const std::string& rigPath, const std::string& meshPath, const PrecomputeSettings& settings, const std::string& methods,
                           const std::string& outPath, std::function<void(const PrecomputeProgress&)> progress = {});

}  // namespace fd
