#pragma once
/// \file rig_file_contents.h
/// What a rig file says (docs/CLI.md, file formats): the mesh, its blendshapes, its units,
/// the features, the stabilisation markers and the blend. A baked rig carries the same; reading the
/// JSON is facedrive/io/rig_file.h's.

#include <optional>
#include <string>
#include <vector>

#include <facedrive/runtime/rig_runtime.h>

namespace fd {

/// Contents of a rig file, validated for types; vertex ranges are checked by Rig::build.
struct RigFile {
    std::string path;      ///< the rig file itself
    std::string meshPath;  ///< resolved against the rig file's folder
    /// The blendshape basis (a glTF file with morph targets or a folder of OBJ shapes),
    /// resolved against the rig file's folder; empty: none.
    std::string blendshapesPath;
    std::string units = "cm";            ///< "mm", "cm" or "m"
    std::vector<FeaturePoint> features;  ///< in file order
    /// Capture markers that move with the skull (features or not: a headband's markers are
    /// not on the skin), for rigid stabilisation.
    std::vector<std::string> stabilize;
    std::optional<double> alpha;  ///< default blend of the hybrid method
};

}  // namespace fd
