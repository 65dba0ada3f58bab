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

#include <memory>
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

/// One frame lifted.
struct LiftedFrame {
    Eigen::MatrixX3d markers;   ///< the lifter's labels() x 3, rig units (NaN: not seen, or left out)
    Eigen::Isometry3d pose;     ///< camera <- head (NaN translation: no face)
    Eigen::VectorXd weights;    ///< the weights solved (empty without a basis)
    double reprojectionPx = 0;  ///< RMS pixels between the model's landmarks and the tracked ones (NaN: no face)
};

/// The lifting frame by frame, causally (what `live --video` runs, and liftLandmarks over a
/// whole track): each frame from the previous one's pose and weights.
class LandmarkLifter {
public:
    /// For a track whose points are named `pointLabels`, in images of `width` x `height`
    /// (`trackFov`: the track's field of view, 0: not known). Errors as liftLandmarks'.
    static Result<LandmarkLifter> create(const RigRuntime& rig, const std::vector<std::string>& pointLabels, int width, int height, double trackFov,
                                         const LiftOptions& options, const std::string& trackName);
    LandmarkLifter(LandmarkLifter&&) noexcept;
    LandmarkLifter& operator=(LandmarkLifter&&) noexcept;
    ~LandmarkLifter();

    /// The lifted features' names: the track's points that are features, then those left out.
    const std::vector<std::string>& labels() const { return m_labels; }
    double fovDegrees() const { return m_fov; }
    int shapeCount() const;
    /// Whether one frame's points (2 per track point, pixels, NaN where lost) show a face.
    bool hasFace(const Eigen::Ref<const Eigen::RowVectorXd>& points) const;
    /// Takes this frame (it has a face) as the neutral one.
    void setNeutral(const Eigen::Ref<const Eigen::RowVectorXd>& points);
    bool hasNeutral() const;
    /// One frame into `out`; false when it shows no face. The first frame with a face is the
    /// neutral one unless setNeutral chose another.
    Result<bool> lift(const Eigen::Ref<const Eigen::RowVectorXd>& points, LiftedFrame& out);

private:
    struct State;
    LandmarkLifter();
    Eigen::MatrixX2d observed(const Eigen::Ref<const Eigen::RowVectorXd>& points) const;
    std::unique_ptr<State> m_state;
    std::vector<std::string> m_labels;
    double m_fov = 0.0;
    int m_lifted = 0;  // the features lifted (the first of m_labels)
};

/// Lifts `track` onto `rig`, whose features named like the track's points (a rig made from
/// a video: facedrive/io/rig_making.h) are the landmarks. Errors (naming `trackName`): fewer
/// than 6 of the track's points are features of the rig, no frame with a face, a neutral
/// frame out of range or without a face, a field of view out of range.
Result<LiftedTake> liftLandmarks(const RigRuntime& rig, const LandmarkTrack& track, const LiftOptions& options, const std::string& trackName);

}  // namespace fd
