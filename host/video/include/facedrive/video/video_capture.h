#pragma once
/// \file video_capture.h
/// Videos and landmark files as captures of a rig, as animate, eval, Python and the Blender
/// add-on take them: tracked (a video), lifted onto the rig's landmark features
/// (facedrive/capture/landmark_lifting.h), and the capture plan set for what comes out: no
/// stabilisation (the lifting removed the head's pose), no retargeting (it is in the rig's
/// space), the rig's units, the neutral frame the lifting took.

#include <optional>
#include <string>

#include <facedrive/capture/capture_plan.h>
#include <facedrive/capture/landmark_lifting.h>
#include <facedrive/core/result.h>
#include <facedrive/runtime/rig_file_contents.h>
#include <facedrive/video/landmark_tracking.h>

namespace fd::video {

/// Whether `path` is a video (a file, or a folder of frames) or a landmark file, not markers.
bool isVideoCapture(const std::string& path);

/// The landmarks of a video (tracked; `report` filled) or of a landmark file.
Result<LandmarkTrack> readLandmarks(const std::string& path, const TrackingOptions& tracking = {}, TrackingReport* report = nullptr,
                                    const TrackingProgress& progress = {});

/// What a capture lifted from a video needs of the plan: it is already in the rig's space
/// (its units, no stabilisation, no retargeting), its neutral frame (0) the rig's rest.
void planForVideo(CapturePlanOptions& plan, const RigFile& rigFile);

struct VideoTake {
    LiftedTake lifted;                       ///< the features, poses and weights per frame
    LandmarkTrack track;                     ///< what was tracked or read
    std::optional<TrackingReport> tracking;  ///< a video's tracking (none for a landmark file)
};

/// `path`'s capture for `rig`: its landmarks lifted (lift.neutralFrame 0, the default, is
/// the first frame with a face), and `plan` set for it (neutral frame, units, no
/// stabilisation or retargeting).
Result<VideoTake> videoCapture(const std::string& path, const RigRuntime& rig, const RigFile& rigFile, LiftOptions lift, CapturePlanOptions& plan,
                               const TrackingProgress& progress = {});

/// The head's motion from the neutral frame, per frame, as CSV (docs/VIDEO.md):
/// `frame,time_s,yaw_deg,pitch_deg,roll_deg,x,y,z`: the rotation R_k R_neutral^T in the
/// camera's axes (+Y up, +X right, +Z towards the camera) as yaw about Y, then pitch about X,
/// then roll about Z; the translation in rig units; empty fields where no face was seen.
/// For a renderer's head bone. Written atomically.
Result<void> writeHeadMotion(const VideoTake& take, const std::string& path);

}  // namespace fd::video
