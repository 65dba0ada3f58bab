#pragma once
/// \file rig_making.h
/// A rig file from a mesh and a capture's neutral frame (`facedrive rig`, Python's
/// facedrive.rig): the units of both decided, the markers aligned and put on the skin, the
/// skull's markers chosen, the basis found, the file written. What it decided is reported,
/// for the caller to show.
#include <optional>
#include <string>
#include <vector>

#include <facedrive/capture/capture_plan.h>
#include <facedrive/capture/rig_fitting.h>
#include <facedrive/core/result.h>
#include <facedrive/io/basis_transfer.h>
#include <facedrive/io/rig_file.h>

namespace fd {

/// What to make a rig from. Errors about a field name it in Error::option.
struct RigRequest {
    std::string meshPath;     ///< OBJ or glTF (.glb, .gltf)
    std::string capturePath;  ///< C3D, TRC or CSV; not read when `features` are given
    /// The features, found by other means (a video rig's landmarks, found on renders of the
    /// mesh: facedrive/video/mesh_landmarks.h): no capture is fitted and nothing stabilised.
    std::vector<FeaturePoint> features;
    /// The blendshape basis: a glTF file with morph targets or a folder of OBJ shapes;
    /// empty: a glTF mesh's own morph targets, if it has any.
    std::string blendshapesPath;
    /// A template with blendshapes (facedrive/io/basis_transfer.h): its shapes carried onto
    /// the mesh become the basis, written beside the rig as <rig>.shapes.glb.
    std::string templatePath;
    std::string outPath;  ///< the rig file (JSON); the mesh and basis are written relative to its folder
    int frame = 0;        ///< the capture frame with the neutral face
    std::vector<Landmark> landmarks;
    std::string units;         ///< the mesh's: "mm", "cm" or "m"; empty: inferred from the head's size
    std::string captureUnits;  ///< empty: decideCaptureUnits
    StabilizationOptions stabilize;
};

/// What makeRig decided, for a report.
struct MadeRig {
    RigFile rig;
    std::string text;      ///< the file as written
    RigFit fit;            ///< alignment, features, residuals, markers off the skin
    double unitScale = 1;  ///< capture units -> mesh units, as the units say (the fit's scale is on top)
    int captureMarkers = 0;
    std::vector<std::string> captureWarnings;  ///< the capture reader's
    std::string unitsHow;                      ///< "given", "inferred: the mesh spans 24.1 cm", ...
    bool unitsUnsure = false;                  ///< the mesh is no human head's size in any unit
    CaptureUnits captureUnits;
    StabilizationChoice stabilization;
    std::string blendshapesPath;             ///< the basis used (empty: none)
    int blendshapes = 0;                     ///< its shapes
    std::vector<std::string> silentShapes;   ///< shapes that move no feature: the markers cannot call for them
    std::optional<TransferReport> transfer;  ///< with a template: how its shapes were carried across
};

/// The units a mesh is read in, and how they were decided.
struct MeshUnits {
    std::string units;    ///< "mm", "cm" or "m"
    std::string how;      ///< "given", "inferred: the mesh spans 24.1 cm", ...
    bool unsure = false;  ///< the mesh is no human head's size in any unit
};

/// `given` when not empty, else the unit in which `mesh` is a human head's size, else glTF's
/// metres or the OBJ default, centimetres (by `meshPath`'s extension).
MeshUnits decideMeshUnits(const std::string& given, const Mesh& mesh, const std::string& meshPath);

/// Makes the rig of `request` and writes it atomically to request.outPath.
Result<MadeRig> makeRig(const RigRequest& request);

}  // namespace fd
