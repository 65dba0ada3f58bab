#pragma once
/// \file landmark_lifting.h
/// From 2D landmarks to 3D features (docs/VIDEO.md): per frame the head's pose and the
/// expression that, seen through a pinhole camera, put the rig's landmark vertices on the
/// tracked points. With a blendshape basis the expression is its weights, solved by the
/// same bounded, regularised solve as for markers (facedrive/runtime/blendshape_solve.h)
/// on the projected residuals; without one the face keeps its neutral shape for the pose.
/// Each tracked point is then put back into 3D at the depth of the model's point, in the
/// head's frame, so the features pass through what the camera saw and the head's motion is
/// gone. How the neutral frame's points sit off the rig's landmarks (who the person is, and
/// the tracker's own bias) is kept as an offset and taken off every frame: the neutral frame
/// lifts to the rig's rest landmarks, and the result is a capture already in the rig's space
/// (for the capture plan: no stabilisation, no retargeting, the rig's units).

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <facedrive/capture/landmark_track.h>
#include <facedrive/capture/marker_set.h>
#include <facedrive/capture/pinhole_camera.h>
#include <facedrive/core/result.h>
#include <facedrive/runtime/blendshape_solve.h>
#include <facedrive/runtime/rig_runtime.h>

namespace fd {

/// What the jaw line's points (isContourLandmark) are to the lifting.
enum class ContourLandmarks {
    Exclude,  ///< left out: they lie on the silhouette and slide over the skin as the head turns
    Fixed,    ///< treated as fixed vertices like the others
};

/// "exclude" or "fixed"; nullopt for anything else.
std::optional<ContourLandmarks> parseContourLandmarks(const std::string& name);

struct LiftOptions {
    /// The camera's vertical field of view, degrees; 0: the track's (its file's fov=), else
    /// kDefaultWebcamFovDegrees.
    double fovDegrees = 0.0;
    int neutralFrame = -1;  ///< the frame with the neutral face; < 0: the first with a face
    ContourLandmarks contour = ContourLandmarks::Exclude;
    BlendshapeSolveOptions solve;  ///< the weights' regularisers (strength is not used)
    int iterations = 4;            ///< alternations of pose and weights per frame
};

struct LiftedTake {
    /// The rig's landmark features (by name) in the head's frame, rig units, at their rest
    /// positions on the neutral frame; a frame without a face (or a point the tracker lost,
    /// or a jaw-line point left out) has missing samples. rateHz is the track's.
    MarkerSet markers;
    std::vector<Eigen::Isometry3d> poses;  ///< camera <- head per frame (identity, with NaN, where no face)
    Eigen::MatrixXd weights;               ///< frames x shapes: the weights the lifting solved (0 columns without a basis)
    std::vector<double> reprojectionPx;    ///< per frame: RMS pixels between the model's landmarks and the tracked ones (NaN: no face)
    int neutralFrame = 0;
    int framesWithoutFace = 0;
    double fovDegrees = 0.0;  ///< the field of view used
};

/// Lifts `track` onto `rig`, whose features named like the track's points (a rig made from
/// a video: facedrive/io/rig_making.h) are the landmarks. Errors (naming `trackName`): fewer
/// than 6 of the track's points are features of the rig, no frame with a face, a neutral
/// frame out of range or without a face, a field of view out of range.
Result<LiftedTake> liftLandmarks(const RigRuntime& rig, const LandmarkTrack& track, const LiftOptions& options, const std::string& trackName);

}  // namespace fd
