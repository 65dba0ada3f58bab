#pragma once
/// \file deformation_transfer.h
/// A template's blendshapes carried onto another head (deformation transfer, Sumner and
/// Popovic 2004, in its gradient-domain form): each head triangle takes the deformation
/// gradient of the template triangle registered nearest to it, and each shape's
/// displacements are the least-squares field with those gradients, one factorised
/// Poisson system solved per shape. Beyond the template's reach the gradients fade
/// smoothly to none, so the shapes fade to zero there; a weak screening towards the
/// template's displacements carried across fixes what gradients cannot (a translation).
#include <vector>

#include <Eigen/Core>

#include <facedrive/core/result.h>
#include <facedrive/precompute/blendshape_rig.h>
#include <facedrive/runtime/mesh.h>

namespace fd {

struct TransferOptions {
    /// Head triangles within `reach` (head units) of the registered template take its
    /// gradients fully; beyond 2 x reach, not at all; smoothly in between. 0: two mean
    /// edge lengths of the coarser of the two meshes.
    double reach = 0.0;
    double screening = 1e-3;  ///< weight of the displacements carried across, per squared mean edge length
};

struct TransferredShapes {
    BlendshapeSet shapes;                                  ///< per head file vertex
    std::vector<double> coverage;                          ///< per head file vertex, 0 (beyond the template) to 1
    std::vector<double> templateMagnitude, headMagnitude;  ///< per shape, largest displacement (head units)
};

/// Carries `shapes` of `templateRest` (both placed on the head by a similarity) onto
/// `head`, through the template's vertices `registered` onto it.
Result<TransferredShapes> transferShapes(const Mesh& templateRest, const BlendshapeSet& shapes, const Eigen::MatrixX3d& registered, const Mesh& head,
                                         const TransferOptions& options);

}  // namespace fd
