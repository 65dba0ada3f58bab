#pragma once
/// \file video_capture.h
/// Videos and landmark files as captures for the commands that run a rig: tracked (a
/// video), lifted onto the rig's landmark features (facedrive/capture/landmark_lifting.h),
/// and the capture plan set for what comes out: no stabilisation (the lifting removed the
/// head's pose), no retargeting (it is in the rig's space), the rig's units, the neutral
/// frame the lifting took.

#include <string>

#include <facedrive/capture/capture_plan.h>
#include <facedrive/capture/landmark_lifting.h>
#include <facedrive/capture/marker_set.h>
#include <facedrive/core/result.h>
#include "deformation_options.h"

namespace fd::cli {

/// Whether `path` is a video (a file or folder of frames) or a landmark file, not markers.
bool isVideoCapture(const std::string& path);

/// The landmarks of a video (tracked, a progress bar on a terminal when `chatty`) or of a landmark file.
Result<LandmarkTrack> landmarksOf(const std::string& path, bool chatty);

/// `path`'s lifted capture for `rig`, with `options` set for it.
Result<LiftedTake> videoCapture(const std::string& path, const RigRuntime& rig, const RigFile& rigFile, const DeformationArgs& args,
                                CapturePlanOptions& options, bool chatty);

}  // namespace fd::cli
