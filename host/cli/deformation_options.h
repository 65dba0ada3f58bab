#pragma once
/// \file deformation_options.h
/// Command-line options shared by the commands that run a rig: precompute readings and
/// the capture plan's retargeting, stabilisation and units.

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <facedrive/capture/capture_plan.h>
#include <facedrive/core/result.h>
#include <facedrive/io/precompute_settings.h>
#include <facedrive/io/rig_file.h>
#include <facedrive/precompute/rig.h>
#include <facedrive/runtime/deformation_method.h>
#include "cleaning_options.h"

namespace fd::cli {

/// Raw option values as typed.
struct DeformationArgs {
    PrecomputeSettings precompute;
    std::string retarget = "spatial";
    std::string retargetRadius = "centre";
    int neutralFrame = 0;
    std::string stabilize;          ///< comma-separated marker labels, "auto", "none", or empty for the rig's list (else auto)
    double rigidToleranceMm = 2.0;  ///< --stabilize auto: how constant "rigid" distances are (mm)
    int maxGapFrames = 10;
    CleaningArgs clean;
    std::string mocapUnits;              ///< empty: the capture file's units, else the rig's
    BlendshapeSolveOptions blendshapes;  ///< --blendshape-l2, -l1, -temporal, -symmetry
    bool regularisersGiven = false;      ///< --blendshape-l2 or -l1 given: not cross-validated
    std::string blendshapeSolver = "active-set";
    double blendshapeStrength = -1.0;          ///< < 0: cross-validated per take
    std::vector<std::string> precomputeGiven;  ///< the precompute options given on the command line
    double fovDegrees = 0.0;                   ///< a video's camera: vertical field of view (0: the landmark file's, else a webcam's)
    std::string contour = "exclude";           ///< a video's jaw-line landmarks: exclude or fixed
    std::string headOut;                       ///< a video's head motion, as CSV (empty: not written)
};

/// The help's groups of options, as a user looks for them; every command that shares an
/// option shows it under the same one.
namespace help {
inline constexpr const char* kInput = "Input and units";
inline constexpr const char* kMethod = "Method";
inline constexpr const char* kBlendshapes = "Blendshapes";
inline constexpr const char* kCleaning = "Cleaning";
inline constexpr const char* kVideo = "Videos";
inline constexpr const char* kChecks = "Guard rails";
inline constexpr const char* kOutput = "Output";
inline constexpr const char* kPrecompute = "Precompute (of a rig file; a baked rig keeps its own)";
inline constexpr const char* kOther = "Options";  ///< CLI11's own
}  // namespace help

/// Options added to `app` from now on are shown under `group` in its help.
inline void optionGroup(CLI::App* app, const char* group) { app->option_defaults()->group(group); }

/// Registers the precompute's options: --geodesics, --pbw-weights, --grbf-kernel,
/// --biharmonic-length.
void addPrecomputeOptions(CLI::App* app, DeformationArgs& args);

/// Registers the precompute's options and --retarget, --retarget-radius, --neutral-frame,
/// --stabilize, --max-gap, --mocap-units, the blendshapes' and the cleaning's on
/// `app`, each under its help group; options added after them fall under help::kOther.
void addDeformationOptions(CLI::App* app, DeformationArgs& args);

/// Registers a video's options (--fov, --jaw-line, and --head-out where `headOut`) under help::kVideo: for the
/// commands that take a video as a capture.
void addVideoOptions(CLI::App* app, DeformationArgs& args, bool headOut = true);

/// Every method's name, for --method checks.
std::vector<std::string> methodNames();

/// --method as given, or nothing: the rig's default, known once it is loaded
/// (RigRuntime::defaultMethod). `toBuild` is what to build the rig for meanwhile.
struct MethodChoice {
    std::optional<DeformationMethod> given;
    DeformationMethod toBuild() const { return given.value_or(kDefaultMethod); }  // the blendshapes' residual needs the same tables
    DeformationMethod resolve(const RigRuntime& rig) const { return given.value_or(rig.defaultMethod()); }
};
MethodChoice methodChoice(const std::string& name);

/// The capture plan's options these arguments give (retargeting, neutral frame,
/// stabilisation, units, gaps); the commands add their own (label map, smoothing, guard
/// rails, the method).
CapturePlanOptions capturePlanOptions(const DeformationArgs& args);

}  // namespace fd::cli
