#pragma once
/// \file landmark_track.h
/// Facial landmarks tracked in a video: 68 named 2D points per frame in pixels (the iBUG
/// 300-W layout that dlib's shape predictor gives), the frames' times and the image size.
/// A frame without a face has missing samples (NaN), like a marker the cameras lost.
/// Written and read as CSV (docs/VIDEO.md): a first line
///   # facedrive landmarks v1 image=640x480 fov=28.648
/// (fov: the camera's vertical field of view in degrees, when known; optional), a header
/// `frame,time_s,<name>_x,<name>_y,...`, one row a frame, empty fields for missing points.

#include <string>
#include <vector>

#include <Eigen/Core>

#include <facedrive/core/result.h>

namespace fd {

/// How many points the iBUG 300-W layout has.
inline constexpr int kFaceLandmarkCount = 68;

/// The 68 points' names in the layout's order: jaw_0..16 (the jaw line, from the subject's
/// right ear to the left), right_brow_0..4, left_brow_0..4, nose_bridge_0..3,
/// nose_base_0..4, right_eye_0..5, left_eye_0..5, outer_lip_0..11, inner_lip_0..7.
/// "Right" is the subject's right (the image's left in a front view).
const std::vector<std::string>& faceLandmarkNames();

/// Whether landmark `index` (0..67) lies on the jaw line: a contour point, which slides over
/// the skin as the head turns rather than staying on one vertex.
inline bool isContourLandmark(int index) { return index >= 0 && index < 17; }

struct LandmarkTrack {
    std::vector<std::string> labels;  ///< one per point (faceLandmarkNames() for a tracker's)
    Eigen::MatrixXd points;           ///< frames x (2 * points): x, y in pixels from the top-left corner; NaN: missing
    std::vector<double> times;        ///< per frame, seconds from the video's start
    int width = 0, height = 0;        ///< the image size in pixels
    double rateHz = 0.0;              ///< the video's frame rate (0: unknown)
    double fovDegrees = 0.0;          ///< the camera's vertical field of view, when the file says (0: not said)

    int frameCount() const { return static_cast<int>(points.rows()); }
    int pointCount() const { return static_cast<int>(labels.size()); }
    /// True when frame k has no sample of point p.
    bool missing(int frame, int point) const;
    /// Frames with no point at all (no face found).
    int framesWithoutFace() const;
};

/// The mean frame rate of increasing `times` (seconds); 0 with fewer than two.
double rateOfTimes(const std::vector<double>& times);

/// Parses landmark CSV text; `name` names it in errors (file, line, column and problem:
/// no or malformed first line, an image size of 0 or over 32768, unknown or duplicate
/// columns, text or infinite values, wrong field counts, times that go back, no frames).
Result<LandmarkTrack> parseLandmarkCsv(const std::string& text, const std::string& name);
Result<LandmarkTrack> readLandmarkCsv(const std::string& path);
/// Whether `text` starts as a landmark file does (its first line), for telling it from a
/// marker CSV.
bool looksLikeLandmarkCsv(const std::string& text);

std::string formatLandmarkCsv(const LandmarkTrack& track);
/// Writes the track atomically.
Result<void> writeLandmarkCsv(const LandmarkTrack& track, const std::string& path);

}  // namespace fd
