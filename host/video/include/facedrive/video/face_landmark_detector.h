#pragma once
/// \file face_landmark_detector.h
/// dlib's face finding, as facedrive uses it: its HOG frontal face detector, and its
/// 68-point shape predictor (Debian's libdlib-data ships the model: CC0, trained on iBUG
/// 300-W). The points come in pixels from the image's top-left corner with pixel (i, j)'s
/// centre at (i + 0.5, j + 0.5), as facedrive's renders and landmark files count them.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <facedrive/capture/landmark_track.h>
#include <facedrive/core/result.h>

namespace fd::video {

/// Where Debian's libdlib-data puts the 68-point model.
inline constexpr const char* kDefaultShapePredictor = "/usr/share/dlib/shape_predictor_68_face_landmarks.dat";

/// Row-major grey pixels, top row first.
struct GrayImage {
    int width = 0, height = 0;
    std::vector<uint8_t> pixels;
};

/// Luma of row-major 8-bit pixels of `channels` components, red, green and blue first (3:
/// RGB, 4: RGBA), into `out` (its buffer reused).
void grayOf(const uint8_t* pixels, int width, int height, GrayImage& out, int channels = 3);

/// 68 x 2: the iBUG 300-W points in faceLandmarkNames() order.
using FaceLandmarks = Eigen::Matrix<double, kFaceLandmarkCount, 2>;

/// A face's box in pixels.
struct FaceBox {
    double left = 0, top = 0, right = 0, bottom = 0;
    double width() const { return right - left; }
    double height() const { return bottom - top; }
};

class FaceLandmarkDetector {
public:
    /// Loads the shape predictor at `modelPath`; fails naming it (and the package that has it).
    static Result<std::unique_ptr<FaceLandmarkDetector>> create(const std::string& modelPath = kDefaultShapePredictor);
    ~FaceLandmarkDetector();

    /// Faces the detector finds anywhere in `image` (searched at most 640 pixels a side),
    /// largest first.
    std::vector<FaceBox> findFaces(const GrayImage& image);
    /// Whether the detector still finds a face overlapping `box` (searched in a crop around it).
    bool faceNear(const GrayImage& image, const FaceBox& box);
    /// The landmarks of the face in `box` (a detector's box).
    FaceLandmarks landmarks(const GrayImage& image, const FaceBox& box);
    /// The detector's box that `previous` landmarks imply, from how the boxes of the last
    /// detection sat around its landmarks: tracking from one frame to the next.
    FaceBox boxAround(const FaceLandmarks& previous) const;
    /// landmarks() of the largest face findFaces() finds; nullopt when none.
    std::optional<FaceLandmarks> detect(const GrayImage& image);

private:
    FaceLandmarkDetector();
    struct State;
    std::unique_ptr<State> m_state;
};

}  // namespace fd::video
