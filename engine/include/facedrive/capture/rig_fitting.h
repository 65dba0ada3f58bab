#pragma once
/// \file rig_fitting.h
/// Making a rig from a capture (`facedrive rig`): align the neutral marker cloud to the
/// mesh, put each marker that sits on the skin on its nearest vertex, and set aside the
/// markers that sit off it (a headband, a marker on a hat or the glasses).

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <facedrive/capture/marker_set.h>
#include <facedrive/core/result.h>
#include <facedrive/numerics/rigid_alignment.h>
#include <facedrive/runtime/mesh.h>
#include <facedrive/runtime/rig_runtime.h>

namespace fd {

/// A marker and where it sits on the mesh: a vertex (0-based), or a point that is
/// snapped to the surface (picked in any 3D tool, in mesh units).
struct Landmark {
    std::string label;
    int vertex = -1;
    std::optional<Eigen::Vector3d> point;
    Landmark(std::string l, int v) : label(std::move(l)), vertex(v) {}
    Landmark(std::string l, const Eigen::Vector3d& p) : label(std::move(l)), point(p) {}
};

/// Inputs of the fit.
struct RigFitOptions {
    int frame = 0;           ///< capture frame with the neutral face
    double unitScale = 1.0;  ///< capture units -> mesh units, as the files' units say
    /// Three or more markers placed by hand: the alignment starts from the similarity they
    /// give. Empty: orientation, scale and position are searched (the conventional and the
    /// 24 axis-aligned orientations, a ladder of scales from the sizes of capture and
    /// mesh, starts at the mesh's extremes), each start refined by a trimmed closest-point
    /// fit with scale.
    std::vector<Landmark> landmarks;
    /// The capture's up axis by its format's convention (MarkerSet::upAxis); the search
    /// prefers the orientation that maps it, and the cloud's front, onto the mesh's +Y up
    /// and +Z front (the convention of glTF, three.js, Maya and facedrive's own data).
    Eigen::Vector3d captureUp = Eigen::Vector3d::UnitY();
    int iterations = 300;  ///< closest-point refinements of the final fit at most
    /// Markers farther than this from the surface, in mean marker spacings, are off the
    /// skin: not features.
    double offSkinSpacing = 0.5;
    /// The fit is refused when the median distance of the on-skin markers from the
    /// surface exceeds this many mean marker spacings, or fewer than half are on the skin.
    double poorFitSpacing = 0.2;
};

/// The result: one feature per on-skin marker, the alignment and how well each fits.
struct RigFit {
    std::vector<FeaturePoint> features;
    std::vector<double> residuals;     ///< per feature: aligned marker to the surface, mesh units
    std::vector<std::string> offSkin;  ///< markers set aside, with their residuals
    std::vector<double> offSkinResiduals;
    SimilarityTransform transform;  ///< capture (in mesh units) -> mesh
    double markerSpacing = 0.0;     ///< mean nearest-marker distance after alignment, mesh units
    int startsTried = 0;            ///< 0 with landmarks
};

/// Fits the capture's markers present in `frame` to the mesh (its seams welded). Errors:
/// too few markers or landmarks, an unknown landmark label or vertex, two markers on one
/// surface point (naming them), a fit too poor to trust (suggesting landmarks).
Result<RigFit> fitMarkersToMesh(const Mesh& mesh, const MarkerSet& capture, const RigFitOptions& options, const std::string& captureName);

}  // namespace fd
