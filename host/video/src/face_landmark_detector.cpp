#include <facedrive/video/face_landmark_detector.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <dlib/image_processing.h>
#include <dlib/image_processing/frontal_face_detector.h>
#include <dlib/image_transforms.h>

#include <facedrive/core/quoted_text.h>

// dlib's generic image interface for GrayImage: its detector and predictor read facedrive's
// frames where they are, with no copy (dlib/image_processing/generic_image.h).
namespace dlib {
template <>
struct image_traits<fd::video::GrayImage> {
    typedef unsigned char pixel_type;
};
}  // namespace dlib

namespace fd::video {

long num_rows(const GrayImage& image) { return image.height; }
long num_columns(const GrayImage& image) { return image.width; }
const void* image_data(const GrayImage& image) { return image.pixels.data(); }
void* image_data(GrayImage& image) { return image.pixels.data(); }
long width_step(const GrayImage& image) { return image.width; }

namespace {

constexpr double kSearchSide = 640.0;  // the detector's cost grows with the pixels; faces stay far above its 80-pixel minimum

Eigen::Vector4d boundsOf(const FaceLandmarks& p) { return {p.col(0).minCoeff(), p.col(1).minCoeff(), p.col(0).maxCoeff(), p.col(1).maxCoeff()}; }

}  // namespace

struct FaceLandmarkDetector::State {
    dlib::frontal_face_detector detector = dlib::get_frontal_face_detector();
    dlib::shape_predictor predictor;
    dlib::array2d<unsigned char> scaled;
    // The last detection's box against its landmarks' bounds: centre offset and size, in
    // units of the bounds' size. dlib's boxes sit about there around its own points.
    Eigen::Vector4d relation{0.0, 0.1, 1.05, 1.05};
};

void grayOf(const uint8_t* pixels, int width, int height, GrayImage& out, int channels) {
    out.width = width, out.height = height;
    out.pixels.resize(static_cast<size_t>(width) * height);
    for (size_t i = 0; i < out.pixels.size(); ++i) {
        const uint8_t* p = pixels + channels * i;
        out.pixels[i] = static_cast<uint8_t>((77 * p[0] + 150 * p[1] + 29 * p[2] + 128) >> 8);
    }
}

FaceLandmarkDetector::FaceLandmarkDetector() : m_state(std::make_unique<State>()) {}
FaceLandmarkDetector::~FaceLandmarkDetector() = default;

Result<std::unique_ptr<FaceLandmarkDetector>> FaceLandmarkDetector::create(const std::string& modelPath) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(modelPath, ec))
        return makeError(ErrorCode::IoError, quote(modelPath) + ": no face landmark model there (Debian's libdlib-data package installs it)");
    std::unique_ptr<FaceLandmarkDetector> d(new FaceLandmarkDetector());
    try {
        dlib::deserialize(modelPath) >> d->m_state->predictor;
    } catch (const std::exception&) {
        return makeError(ErrorCode::InvalidInput, quote(modelPath) + ": not a dlib shape predictor");
    }
    if (d->m_state->predictor.num_parts() != kFaceLandmarkCount)
        return makeError(ErrorCode::InvalidInput,
                         quote(modelPath) + ": a model of " + std::to_string(d->m_state->predictor.num_parts()) + " points, not the 68 of iBUG 300-W");
    return d;
}

std::vector<FaceBox> FaceLandmarkDetector::findFaces(const GrayImage& image) {
    State& s = *m_state;
    const double scale = std::min(1.0, kSearchSide / std::max(image.width, image.height));
    std::vector<dlib::rectangle> found;
    if (scale < 1.0) {
        s.scaled.set_size(std::lround(image.height * scale), std::lround(image.width * scale));
        dlib::resize_image(image, s.scaled);
        found = s.detector(s.scaled);
    } else {
        found = s.detector(image);
    }
    std::vector<FaceBox> boxes;
    for (const dlib::rectangle& r : found) boxes.push_back({r.left() / scale, r.top() / scale, (r.right() + 1) / scale, (r.bottom() + 1) / scale});
    std::sort(boxes.begin(), boxes.end(), [](const FaceBox& a, const FaceBox& b) { return a.width() * a.height() > b.width() * b.height(); });
    return boxes;
}

bool FaceLandmarkDetector::faceNear(const GrayImage& image, const FaceBox& box) {
    // A crop of twice the box, scaled so the face is about 120 pixels wide: a cheap search.
    State& s = *m_state;
    const double cx = 0.5 * (box.left + box.right), cy = 0.5 * (box.top + box.bottom), side = 2.0 * std::max(box.width(), box.height());
    const double scale = std::min(1.0, 240.0 / side);
    const long x0 = std::max(0L, std::lround(cx - side / 2)), y0 = std::max(0L, std::lround(cy - side / 2));
    const long x1 = std::min<long>(image.width, std::lround(cx + side / 2)), y1 = std::min<long>(image.height, std::lround(cy + side / 2));
    if (x1 - x0 < 16 || y1 - y0 < 16) return false;
    const auto crop = dlib::sub_image(image, dlib::rectangle(x0, y0, x1 - 1, y1 - 1));  // a view, not a copy
    s.scaled.set_size(std::max(1L, std::lround((y1 - y0) * scale)), std::max(1L, std::lround((x1 - x0) * scale)));
    dlib::resize_image(crop, s.scaled);
    for (const dlib::rectangle& r : s.detector(s.scaled)) {
        const FaceBox found{x0 + r.left() / scale, y0 + r.top() / scale, x0 + (r.right() + 1) / scale, y0 + (r.bottom() + 1) / scale};
        const double w = std::min(found.right, box.right) - std::max(found.left, box.left),
                     h = std::min(found.bottom, box.bottom) - std::max(found.top, box.top);
        if (w > 0 && h > 0 && w * h > 0.3 * std::min(found.width() * found.height(), box.width() * box.height())) return true;
    }
    return false;
}

FaceLandmarks FaceLandmarkDetector::landmarks(const GrayImage& image, const FaceBox& box) {
    const dlib::rectangle r(std::lround(box.left), std::lround(box.top), std::lround(box.right) - 1, std::lround(box.bottom) - 1);
    const dlib::full_object_detection shape = m_state->predictor(image, r);
    FaceLandmarks points;
    for (int i = 0; i < kFaceLandmarkCount; ++i) points.row(i) << shape.part(i).x() + 0.5, shape.part(i).y() + 0.5;
    return points;
}

FaceBox FaceLandmarkDetector::boxAround(const FaceLandmarks& previous) const {
    const Eigen::Vector4d b = boundsOf(previous);
    const Eigen::Vector4d& rel = m_state->relation;
    const double w = b[2] - b[0], h = b[3] - b[1], cx = 0.5 * (b[0] + b[2]) + rel[0] * w, cy = 0.5 * (b[1] + b[3]) + rel[1] * h;
    return {cx - 0.5 * rel[2] * w, cy - 0.5 * rel[3] * h, cx + 0.5 * rel[2] * w, cy + 0.5 * rel[3] * h};
}

std::optional<FaceLandmarks> FaceLandmarkDetector::detect(const GrayImage& image) {
    const std::vector<FaceBox> faces = findFaces(image);
    if (faces.empty()) return std::nullopt;
    const FaceBox& box = faces.front();
    FaceLandmarks points = landmarks(image, box);
    const Eigen::Vector4d b = boundsOf(points);
    const double w = b[2] - b[0], h = b[3] - b[1];
    if (w > 1 && h > 1)
        m_state->relation << (0.5 * (box.left + box.right) - 0.5 * (b[0] + b[2])) / w, (0.5 * (box.top + box.bottom) - 0.5 * (b[1] + b[3])) / h,
            box.width() / w, box.height() / h;
    return points;
}

}  // namespace fd::video
