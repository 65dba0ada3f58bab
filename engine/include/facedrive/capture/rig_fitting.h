#pragma once
/// \file rig_fitting.h
/// Making a rig from a capture: align the neutral marker cloud to the mesh and put each
/// marker on its nearest vertex (`facedrive rig`).

#include <string>
#include <utility>
#include <vector>

#include <facedrive/capture/marker_set.h>
#include <facedrive/mesh/mesh.h>
#include <facedrive/core/result.h>
#include <facedrive/deform/rig.h>
#include <facedrive/numerics/rigid_alignment.h>

namespace fd {

/// Inputs of the fit.
struct RigFitOptions {
    int frame = 0;            ///< capture frame with the neutral face
    double unitScale = 1.0;   ///< capture units -> mesh units
    /// Marker label -> mesh vertex pairs (three or more) for the initial similarity, refined
    /// by closest points with its scale; empty: the shared axes (+Y up, +Z out of the face)
    /// and units (scale 1), the frontmost marker on the frontmost vertex, refined rigidly.
    std::vector<std::pair<std::string, int>> landmarks;
    int iterations = 300;     ///< closest-point refinements at most (stops when it settles)
};

/// The result: one feature per marker, the alignment and how well each marker fits.
struct RigFit {
    std::vector<FeaturePoint> features;
    std::vector<double> residuals;  ///< per feature, distance from the aligned marker to its vertex
    SimilarityTransform transform;  ///< capture (in mesh units) -> mesh
};

/// Fits the capture's markers present in `frame` to the mesh. Errors: too few markers or
/// landmarks, an unknown landmark label or vertex, two markers on one vertex (naming them).
Result<RigFit> fitMarkersToMesh(const Mesh& mesh, const MarkerSet& capture, const RigFitOptions& options, const std::string& captureName);

}  // namespace fd
