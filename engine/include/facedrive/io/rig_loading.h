#pragma once
/// \file rig_loading.h
/// A rig to run from a path: a rig file (JSON) whose precompute runs now, or a baked rig
/// (.fdrig) loaded as it is. The tools' one way in; an embedder that ships baked rigs
/// needs only facedrive/runtime/baked_rig.h.

#include <optional>
#include <string>
#include <utility>
#include <variant>

#include <facedrive/core/result.h>
#include <facedrive/io/rig_file.h>
#include <facedrive/precompute/rig.h>
#include <facedrive/runtime/baked_rig.h>

namespace fd {

/// The file at `path` as it is: a baked rig (told by its magic number) or a rig file.
Result<std::variant<RigFile, BakedRig>> readRigOrBakedRig(const std::string& path);

/// Loads and checks the rig file's mesh, then builds the rig from its features.
Result<Rig> buildRigFromFile(const RigFile& file, const RigOptions& options);

struct LoadedRig {
    RigFile file;
    RigRuntime runtime;
    std::optional<RigTimings> precompute;  ///< set for a rig file (its precompute ran)
    std::optional<std::string> bakedWith;  ///< set for a baked rig: its precompute's options
    double loadSeconds = 0.0;              ///< reading (and, for a rig file, the precompute)
};

/// A baked rig when the file starts with its magic number, else a rig file built with
/// `options`. `meshPath`, when not empty: a rig file's mesh is replaced by it; a baked
/// rig's must be the same mesh (same vertices and triangles), else an error.
Result<LoadedRig> loadRig(const std::string& path, const RigOptions& options, const std::string& meshPath = "");

/// A rig's file contents and its mesh, without the precompute: a rig file's mesh file, or
/// a baked rig's rest mesh.
Result<std::pair<RigFile, Mesh>> loadRigMesh(const std::string& path);

/// Whether `mesh` is exactly the mesh `runtime` was made for; the error says the first
/// difference (`meshName` names the mesh, `rigName` the rig).
Result<void> checkSameMesh(const RigRuntime& runtime, const Mesh& mesh, const std::string& rigName, const std::string& meshName);

}  // namespace fd
