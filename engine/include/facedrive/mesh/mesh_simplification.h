#pragma once
/// \file mesh_simplification.h
/// A coarser mesh of the same surface, made of a subset of the fine mesh's vertices
/// (half-edge collapses, shortest edge first): what the precompute solves on when a head is
/// far denser than its features' spacing needs (docs/MULTILEVEL.md).
#include <vector>

#include <facedrive/core/result.h>
#include <facedrive/runtime/mesh.h>

namespace fd {

struct SimplifiedMesh {
    Mesh mesh;                      ///< the coarse vertices in the fine mesh's order
    std::vector<int> fineVertex;    ///< per coarse vertex, the fine vertex it is
    std::vector<int> coarseVertex;  ///< per fine vertex, its coarse vertex, or -1
};

/// Collapses edges of `fine` (which must pass checkMesh) until `targetVertices` remain or
/// no collapse is left that keeps the surface as it was: a manifold with the same holes,
/// no triangle turned over or made a sliver. No vertex moves (the coarse ones keep their
/// exact positions) and every vertex of `keep` stays. Fails if one of `keep` is out of range.
Result<SimplifiedMesh> simplifyMesh(const Mesh& fine, int targetVertices, const std::vector<int>& keep);

}  // namespace fd
