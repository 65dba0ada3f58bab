#pragma once
/// \file blendshape_files.h
/// A blendshape basis from a file: a glTF file's morph targets (named as the file names
/// them), or a folder of OBJ files, one per shape in the mesh's vertex order, named by
/// their stems (docs/BLENDSHAPES.md).

#include <string>

#include <facedrive/core/result.h>
#include <facedrive/precompute/blendshape_rig.h>
#include <facedrive/runtime/mesh.h>

namespace fd {

/// The basis `path` gives `mesh`. A glTF basis whose mesh is `mesh` itself gives its
/// deltas as they are; one made for another export of it (welded, reordered, turned, in
/// other units) finds each vertex by position (facedrive/numerics/point_matching.h) and
/// turns and scales the deltas with it. Errors name the file, the shape and the problem:
/// no shapes, a vertex count that is not the mesh's (OBJ), a mesh that is not the
/// basis's (glTF), non-finite values.
Result<BlendshapeSet> readBlendshapes(const std::string& path, const Mesh& mesh);

}  // namespace fd
