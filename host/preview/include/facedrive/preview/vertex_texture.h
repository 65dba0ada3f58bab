#pragma once
/// \file vertex_texture.h
/// A colour map seen through the vertices: each vertex coloured by the texture at its UV
/// (bilinear), for the preview renderer's per-vertex colours. On a scan of ten thousand
/// vertices that keeps brows, lips and the skin's tone, not the pores (docs/VIDEO.md).

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace fd::preview {

/// #V x 3 RGB in [0, 1] of the row-major RGB8 `rgb` (width x height) at `uvs` (#V x 2,
/// glTF's: (0, 0) the top-left corner, wrapping); a vertex without a UV (NaN) gets `fallback`.
std::vector<float> textureColors(const Eigen::MatrixX2d& uvs, const std::vector<uint8_t>& rgb, int width, int height, const Eigen::Vector3f& fallback);

}  // namespace fd::preview
