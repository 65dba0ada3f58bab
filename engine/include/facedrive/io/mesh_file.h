#pragma once
/// \file mesh_file.h
/// A face mesh from whatever file holds it: Wavefront OBJ, or glTF 2.0 (.glb, .gltf: the
/// mesh with morph targets, else the largest; facedrive/io/gltf_mesh.h), checked as every
/// precompute needs (facedrive/mesh/mesh_check.h).

#include <string>

#include <facedrive/core/result.h>
#include <facedrive/runtime/mesh.h>

namespace fd {

/// The mesh of `path` by its extension, in the file's vertex order and units (a glTF
/// scene's, metres by the standard), after checkMesh.
Result<Mesh> readMeshFile(const std::string& path);

}  // namespace fd
