#pragma once
/// \file video_input.h
/// A video or landmark file given to a command that runs a rig (animate, eval): lifted onto
/// the rig (facedrive/video/video_capture.h) with the command line's options, the tracking
/// reported on the terminal.

#include <string>

#include <facedrive/video/video_capture.h>
#include "deformation_options.h"

namespace fd::cli {

/// The lifting's options from the command line's (--fov, --jaw-line, --neutral-frame, the
/// blendshape solve's regularisers).
LiftOptions liftOptions(const DeformationArgs& args);

/// A bar on stderr for a video's tracking, redrawn every 10 frames (end it with a newline).
video::TrackingProgress trackingBar();

/// `path`'s capture for the rig, `options` set for it; a progress bar and a line about the
/// tracking on stderr when `chatty`, a warning for frames without a face; the head's motion
/// written to args.headOut when given.
Result<MarkerSet> videoMarkers(const std::string& path, const RigRuntime& rig, const RigFile& rigFile, const DeformationArgs& args, CapturePlanOptions& options,
                               bool chatty);

}  // namespace fd::cli
