#pragma once
/// \file basis_transfer.h
/// A head without blendshapes given a template's (`facedrive transfer`, `rig --template`):
/// the template aligned to the head as `rig` aligns a capture (orientation, scale and
/// position searched, or from landmarks), registered onto it (non-rigid ICP), its shapes
/// carried across (deformation transfer) and written as the head with named morph targets
/// (.glb) or a folder of OBJ shapes, either a basis for `rig --blendshapes`.
#include <string>
#include <utility>
#include <vector>

#include <facedrive/core/result.h>
#include <facedrive/numerics/rigid_alignment.h>
#include <facedrive/precompute/deformation_transfer.h>
#include <facedrive/precompute/template_registration.h>

namespace fd {

struct TransferRequest {
    std::string templatePath;                    ///< a mesh with morph targets (glTF), or a mesh whose basis templateBasis gives
    std::string templateBasis;                   ///< empty: the template's own morph targets
    std::string headPath;                        ///< OBJ or glTF
    std::string outPath;                         ///< .glb, or a folder for OBJ shapes (NAME.obj each)
    std::vector<std::pair<int, int>> landmarks;  ///< template vertex -> head vertex (0-based), three or more
    RegistrationOptions registration;
    TransferOptions transfer;
    /// The fit is refused when the template's vertices that reach the head lie farther
    /// from it than this many head edge lengths (median), or fewer than a third reach it.
    double poorFitEdges = 1.0;
};

struct TransferReport {
    int templateVertices = 0, headVertices = 0;
    SimilarityTransform alignment;  ///< template -> head
    int startsTried = 0;            ///< 0 with landmarks
    double headEdge = 0;            ///< the head's mean edge length (its units)
    double residualEdges = 0;       ///< median distance of the template from the head after the fit, in head edges
    double residualP90Edges = 0;
    double reached = 0;  ///< share of the template's vertices that reach the head
    double covered = 0;  ///< share of the head's vertices the shapes fully cover
    std::vector<std::string> names;
    std::vector<double> templateMagnitude, headMagnitude;  ///< per shape, head units
    double seconds = 0;
};

/// Transfers and writes atomically; on any error nothing is written.
Result<TransferReport> transferBasis(const TransferRequest& request);

}  // namespace fd
