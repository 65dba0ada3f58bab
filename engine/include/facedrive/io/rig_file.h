#pragma once
/// \file rig_file.h
/// The rig JSON file (docs/CLI.md, file formats): mesh path relative to the rig file, units, feature
/// name -> 0-based vertex index, stabilisation markers, blend alpha.

#include <optional>
#include <string>
#include <vector>

#include <facedrive/core/result.h>
#include <facedrive/deform/rig_runtime.h>

namespace fd {

/// Contents of a rig file, validated for types; vertex ranges are checked by Rig::build.
/// A baked rig carries the same (facedrive/io/baked_rig.h).
struct RigFile {
    std::string path;                    ///< the rig file itself
    std::string meshPath;                ///< resolved against the rig file's folder
    std::string units = "cm";            ///< "mm", "cm" or "m"
    std::vector<FeaturePoint> features;  ///< in file order
    /// Capture markers that move with the skull (features or not: a headband's markers are
    /// not on the skin), for rigid stabilisation.
    std::vector<std::string> stabilize;
    std::optional<double> alpha;         ///< default blend of the hybrid method
};

/// Reads and validates a rig file; errors name the file, the line (for JSON syntax)
/// or the key, and the problem.
Result<RigFile> readRigFile(const std::string& path);

/// Parses rig JSON text; `path` names it in errors and anchors the relative mesh path.
Result<RigFile> parseRigFile(const std::string& text, const std::string& path);

/// JSON text of a rig file (mesh path written as given).
std::string formatRigFile(const RigFile& rig, const std::string& meshPathAsWritten);

/// Metres per unit for "mm", "cm", "m"; nullopt for anything else.
std::optional<double> metresPerUnit(const std::string& units);

}  // namespace fd
