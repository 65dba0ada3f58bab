#pragma once
/// \file gltf_preparation.h
/// What a glTF file needs before Debian's tinygltf (2.7) can parse it: its
/// EXT_meshopt_compression buffer views decoded (meshoptimizer) into one buffer, and its
/// images and textures set aside (facedrive reads geometry; a KTX2 or missing texture
/// must not stop it). Internal to the glTF reader.

#include <string>

#include <facedrive/core/result.h>

namespace fd {

/// The file's bytes ready for tinygltf: a GLB (`binary`) or glTF JSON whose buffers
/// tinygltf resolves against the file's folder.
struct PreparedGltf {
    std::string bytes;
    bool binary = false;
};

/// Reads `path` (.glb or .gltf) and prepares it; errors name the file and the problem.
Result<PreparedGltf> prepareGltf(const std::string& path);

}  // namespace fd
