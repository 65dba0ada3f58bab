#pragma once
/// \file live_video.h
/// `live --video`: a camera (V4L2, /dev/videoN) or a video file as the live source. Each
/// frame's landmarks are tracked (dlib) and lifted onto the rig
/// (facedrive/capture/landmark_lifting.h), and the session gets them as a frame of feature
/// markers in the rig's space. A file is paced at its own frame times, as a camera
/// delivers its frames, so that it stands in for one.
#include <chrono>
#include <memory>
#include <string>

#include <facedrive/capture/landmark_lifting.h>
#include <facedrive/capture/marker_frame.h>
#include <facedrive/capture/marker_set.h>
#include <facedrive/video/landmark_tracking.h>
#include <facedrive/video/video_source.h>
#include "deformation_options.h"

namespace fd::cli {

class LiveVideo {
public:
    using Clock = std::chrono::steady_clock;

    /// Opens `path` for `rig` (a rig made from a video: its features are the landmarks).
    static Result<LiveVideo> open(const std::string& path, const RigRuntime& rig, const DeformationArgs& args);

    /// The next frame's features into `out` (numbered in decoding order; none where the frame
    /// shows no face) and the moment it arrived, paced for a file; false at the end.
    Result<bool> next(MarkerFrame& out, Clock::time_point& arrival);

    double rateHz() const { return m_rateHz; }
    const std::string& description() const { return m_source->description(); }

private:
    std::string m_path;
    std::unique_ptr<video::VideoSource> m_source;
    std::unique_ptr<video::LandmarkTracker> m_tracker;
    std::unique_ptr<LandmarkLifter> m_lifter;
    bool m_paced = true;
    double m_rateHz = 0.0;
    Clock::time_point m_start;
    video::VideoFrame m_frame;
    Eigen::RowVectorXd m_points;
    LiftedFrame m_lifted;
};

/// The neutral face of a rig driven from a video: its rest features (the lifting puts the
/// video's neutral frame there).
MarkerSet restFeatures(const RigRuntime& rig, const std::string& units);

}  // namespace fd::cli
