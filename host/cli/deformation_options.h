#pragma once
/// \file deformation_options.h
/// Command-line options shared by `animate` and `eval`: precompute readings and
/// retargeting choices.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <facedrive/capture/capture_to_features.h>
#include <facedrive/deform/deformation_method.h>
#include <facedrive/core/result.h>
#include <facedrive/capture/marker_set.h>
#include <facedrive/deform/rig.h>
#include <facedrive/io/rig_file.h>

namespace fd::cli {

/// Raw option values as typed.
struct DeformationArgs {
    std::string geodesics = "marching";
    std::string pbwWeights = "cos";
    std::string grbfKernel = "multiquadric";
    std::string retarget = "spatial";
    std::string retargetRadius = "centre";
    int neutralFrame = 0;
    std::string stabilize;  ///< comma-separated feature names, "none", or empty for the rig's list
    int maxGapFrames = 10;
    std::string mocapUnits;  ///< empty: the capture file's units, else the rig's
    double biharmonicLength = 0.0;  ///< 0: automatic
};

/// Registers --geodesics, --pbw-weights, --grbf-kernel, --biharmonic-length, --retarget,
/// --retarget-radius, --neutral-frame, --stabilize, --max-gap and --mocap-units on `app`.
void addDeformationOptions(CLI::App* app, DeformationArgs& args);

/// The rig options the arguments select; the tables only some methods need are built
/// when one of `methods` needs them.
RigOptions rigOptionsFrom(const DeformationArgs& args, const std::vector<DeformationMethod>& methods);

/// Every method's name, for --method checks.
std::vector<std::string> methodNames();

/// The capture options the arguments select for `rig` and `capture`. Units: --mocap-units,
/// else what the file says (C3D POINT:UNITS, TRC header), else the rig's. Fails on a
/// --stabilize name that is not a feature of the rig.
Result<CaptureOptions> captureOptionsFrom(const DeformationArgs& args, const Rig& rig, const RigFile& rigFile, const MarkerSet& capture);

}  // namespace fd::cli
