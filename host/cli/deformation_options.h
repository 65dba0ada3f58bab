#pragma once
/// \file deformation_options.h
/// Command-line options shared by `animate` and `eval`: precompute readings and
/// retargeting choices.

#include <optional>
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
    std::string stabilize;  ///< comma-separated marker labels, "auto", "none", or empty for the rig's list (else auto)
    double rigidToleranceMm = 2.0;  ///< --stabilize auto: how constant "rigid" distances are (mm)
    int maxGapFrames = 10;
    std::string mocapUnits;  ///< empty: the capture file's units, else the rig's
    double biharmonicLength = 0.0;  ///< 0: automatic
    std::vector<std::string> precomputeGiven;  ///< the precompute options given on the command line
};

/// Registers the precompute's options: --geodesics, --pbw-weights, --grbf-kernel,
/// --biharmonic-length.
void addPrecomputeOptions(CLI::App* app, DeformationArgs& args);

/// Registers the precompute's options and --retarget, --retarget-radius, --neutral-frame,
/// --stabilize, --max-gap and --mocap-units on `app`.
void addDeformationOptions(CLI::App* app, DeformationArgs& args);

/// The rig options the arguments select; the tables only some methods need are built
/// when one of `methods` needs them.
RigOptions rigOptionsFrom(const DeformationArgs& args, const std::vector<DeformationMethod>& methods);

/// The precompute's options as text, as a baked rig records them: "geodesics marching,
/// pbw-weights cos, biharmonic-length 1.2 (automatic); methods hybrid biharmonic".
std::string precomputeText(const DeformationArgs& args, const std::vector<DeformationMethod>& methods, std::optional<double> biharmonicLength);

/// Every method's name, for --method checks.
std::vector<std::string> methodNames();

/// How the stabilisation markers were chosen, for the report.
struct StabilizationChoice {
    std::vector<std::string> labels;
    std::string how;      ///< e.g. "the rig's list", "found: distances within 0.4 mm"
    std::string warning;  ///< set when an implicit auto search found no rigid set
};

/// Units of a capture: --mocap-units, else what the file says (C3D POINT:UNITS, TRC
/// header), else `fallback`.
std::string captureUnits(const std::string& mocapUnitsOption, const MarkerSet& capture, const std::string& fallback);

/// The stabilisation markers (capture columns) --stabilize selects: named labels, the
/// rig's list when none are given, else the most rigid set of the take (`auto`, the
/// default; an explicit `auto` that finds none is an error, the implicit one a warning),
/// or none. Fails on a label that is not in the capture.
Result<std::vector<int>> stabilizationMarkers(const DeformationArgs& args, const std::vector<std::string>& rigList, const MarkerSet& capture,
                                              const std::string& captureName, const std::string& captureUnits, StabilizationChoice& choice);

/// "A, B, C (how)" for the report.
std::string stabilizationText(const StabilizationChoice& choice);

/// The capture options the arguments select for `animate` and `eval`.
Result<CaptureOptions> captureOptionsFrom(const DeformationArgs& args, const RigFile& rigFile, const MarkerSet& capture, const std::string& captureName,
                                          StabilizationChoice& choice);

}  // namespace fd::cli
