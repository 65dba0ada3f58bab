#pragma once
/// \file landmark_tracking.h
/// A video's facial landmarks, frame by frame: the detector where the face is lost (and on
/// the first frame), else the box the previous frame's landmarks imply, with the detector
/// asked now and then whether the face is still there (docs/VIDEO.md). A frame without a
/// face gets missing samples, not an error.

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <facedrive/capture/landmark_track.h>
#include <facedrive/core/result.h>
#include <facedrive/video/face_landmark_detector.h>
#include <facedrive/video/video_source.h>

namespace fd::video {

struct TrackingOptions {
    double fovDegrees = 0.0;  ///< the camera's vertical field of view, written into the track (0: not known)
    int verifyEvery = 15;     ///< frames between asking the detector whether the tracked face is still there
    double folderRateHz = 0;  ///< a folder of images' frame rate (0: 30)
    std::string modelPath = kDefaultShapePredictor;
};

struct TrackingReport {
    std::string description;  ///< the video's (VideoSource::description)
    int frames = 0, withoutFace = 0, detections = 0, corruptPackets = 0;
    double seconds = 0.0;  ///< decoding and tracking
};

/// Each frame as it is tracked, with its landmarks (nullptr: no face): for previews.
using TrackedFrameSink = std::function<Result<void>(const VideoFrame&, const FaceLandmarks*)>;
/// Frames done and the total expected (0: unknown).
using TrackingProgress = std::function<void(int done, long total)>;

/// The tracking frame by frame (what trackVideo runs, and `live --video`).
class LandmarkTracker {
public:
    static Result<LandmarkTracker> create(const TrackingOptions& options);
    /// This frame's 68 landmarks; nullopt where it shows no face.
    std::optional<FaceLandmarks> next(const VideoFrame& frame);
    int detections() const { return m_detections; }

private:
    std::unique_ptr<FaceLandmarkDetector> m_detector;
    int m_verifyEvery = 15;
    GrayImage m_gray;
    std::optional<FaceLandmarks> m_previous;
    int m_sinceCheck = 0, m_detections = 0;
};

/// Tracks the video (file or folder of images) at `path`. Fails naming it when it cannot be
/// decoded, has no frames, or no frame has a face.
Result<LandmarkTrack> trackVideo(const std::string& path, const TrackingOptions& options, TrackingReport* report = nullptr, const TrackedFrameSink& sink = {},
                                 const TrackingProgress& progress = {});

}  // namespace fd::video
