#pragma once
/// \file rig_file.h
/// The rig JSON file (docs/CLI.md, file formats): mesh path relative to the rig file, units, feature
/// name -> 0-based vertex index, stabilisation markers, blend alpha.

#include <string>
#include <vector>

#include <facedrive/core/result.h>
#include <facedrive/core/units.h>
#include <facedrive/runtime/rig_file_contents.h>

namespace fd {

/// Reads and validates a rig file; errors name the file, the line (for JSON syntax)
/// or the key, and the problem.
Result<RigFile> readRigFile(const std::string& path);

/// Parses rig JSON text; `path` names it in errors and anchors the relative mesh path.
Result<RigFile> parseRigFile(const std::string& text, const std::string& path);

/// JSON text of a rig file (mesh and blendshape paths written as given; none: no entry).
std::string formatRigFile(const RigFile& rig, const std::string& meshPathAsWritten, const std::string& blendshapesPathAsWritten = "");

}  // namespace fd
