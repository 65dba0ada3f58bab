#pragma once
/// \file demo_basis.h
/// A procedural blendshape basis for any mesh, for benchmarks and tests: Gaussian bumps of
/// motion spread over the mesh's box, each along its own direction, 5% of the mesh's size
/// at its peak, named in _L/_R pairs. Defined by position, so copies of a vertex agree.

#include <facedrive/precompute/blendshape_rig.h>
#include <facedrive/runtime/mesh.h>

namespace fd::toolkit {

/// `shapes` bumps of radius `radius` (a fraction of the box's diagonal). Beyond three
/// radii a bump is exactly zero, so a small radius gives shapes as local as a face's own
/// (the ARKit shapes each move a part of the face) and a sparse table.
BlendshapeSet makeDemoBasis(const Mesh& mesh, int shapes, double radius);

}  // namespace fd::toolkit
