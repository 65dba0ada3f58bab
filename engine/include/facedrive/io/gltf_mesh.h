#pragma once
/// \file gltf_mesh.h
/// A face from a glTF 2.0 file (.glb, .gltf) as real tools write it: the mesh, its morph
/// targets (a blendshape basis, named as the file names them) and the file's animation
/// of their weights. Read with tinygltf; KHR_mesh_quantization accessors (integer and
/// normalised components, sparse accessors) are dequantised, and EXT_meshopt_compression
/// buffers (gltfpack's) decoded with meshoptimizer before tinygltf parses the file.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <facedrive/core/result.h>
#include <facedrive/runtime/mesh.h>

namespace fd {

/// The file's animation of the mesh's morph target weights (sampled at its keys).
struct MorphWeightAnimation {
    std::string name;
    std::vector<double> times;  ///< seconds, increasing
    Eigen::MatrixXd weights;    ///< times x targets
};

struct GltfMesh {
    /// The positions in the scene's space (the node's transforms applied; glTF's metres,
    /// +Y up) and the triangles of every triangle primitive, in the file's vertex order
    /// (the primitives' vertices one after the other).
    Mesh mesh;
    std::string name;                       ///< the node's (else the mesh's) name
    std::vector<std::string> targetNames;   ///< mesh.extras.targetNames, else "target<k>"
    std::vector<Eigen::MatrixX3d> targets;  ///< per target, #V x 3 position deltas in the scene's space
    std::optional<MorphWeightAnimation> animation;
    /// #V x 2 TEXCOORD_0 (glTF's: (0, 0) the image's top-left corner), NaN for a primitive
    /// without; empty when no primitive has them.
    Eigen::MatrixX2d uvs;
};

/// Reads the mesh that has morph targets (the largest such, by vertices), else the
/// largest mesh. Errors name the file and what is wrong: not glTF 2.0, an extension it
/// requires that facedrive cannot read, no triangle mesh, accessors that do not fit their
/// buffers, primitives whose targets differ, non-finite positions or deltas.
Result<GltfMesh> readGltfMesh(const std::string& path);

/// Whether `path` names a glTF file (.glb or .gltf, any case).
bool isGltfPath(const std::string& path);

}  // namespace fd
