#pragma once
/// \file mesh_colors.h
/// A head's colour map at its vertices (facedrive/preview/vertex_texture.h), the image
/// decoded by FFmpeg: what `render --texture` and `rig --video --texture` draw the skin with,
/// so that a face tracker sees brows, lips and eyes as a camera would.

#include <string>
#include <vector>

#include <facedrive/core/result.h>

namespace fd::video {

/// #V x 3 RGB in [0, 1]: the image at `imagePath` at the TEXCOORD_0 of the glTF mesh at
/// `meshPath`, which must have `vertexCount` vertices. Fails naming the file when the mesh
/// is no glTF file with UVs or the image cannot be decoded.
Result<std::vector<float>> meshTextureColors(const std::string& meshPath, const std::string& imagePath, int vertexCount);

}  // namespace fd::video
