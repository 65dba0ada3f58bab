#include <facedrive/video/landmark_tracking.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

#include <facedrive/core/quoted_text.h>

namespace fd::video {
namespace {

/// Tracked landmarks that no longer look like a face's: collapsed, grown or shrunk by half
/// in a frame, or mostly outside the image. Then the detector looks again.
bool lostTrack(const FaceLandmarks& now, const FaceLandmarks& before, int width, int height) {
    const auto extent = [](const FaceLandmarks& p) { return (p.colwise().maxCoeff() - p.colwise().minCoeff()).norm(); };
    const double a = extent(now), b = extent(before);
    if (!(a > 8.0) || a > 1.5 * b || a < 0.67 * b) return true;
    const Eigen::RowVector2d centre = now.colwise().mean();
    return centre.x() < 0 || centre.y() < 0 || centre.x() > width || centre.y() > height;
}

}  // namespace

Result<LandmarkTracker> LandmarkTracker::create(const TrackingOptions& options) {
    auto detector = FaceLandmarkDetector::create(options.modelPath);
    if (!detector) return detector.error();
    LandmarkTracker tracker;
    tracker.m_detector = std::move(*detector);
    tracker.m_verifyEvery = options.verifyEvery;
    return tracker;
}

std::optional<FaceLandmarks> LandmarkTracker::next(const VideoFrame& frame) {
    grayOf(frame.rgb.data(), frame.width, frame.height, m_gray);
    std::optional<FaceLandmarks> points;
    if (m_previous) {
        points = m_detector->landmarks(m_gray, m_detector->boxAround(*m_previous));
        if (lostTrack(*points, *m_previous, m_gray.width, m_gray.height) ||
            (++m_sinceCheck >= m_verifyEvery && !m_detector->faceNear(m_gray, m_detector->boxAround(*points)))) {
            points.reset();
            m_sinceCheck = 0;
        }
    }
    if (!points) {
        points = m_detector->detect(m_gray);
        ++m_detections, m_sinceCheck = 0;
    }
    m_previous = points;
    return points;
}

Result<LandmarkTrack> trackVideo(const std::string& path, const TrackingOptions& options, TrackingReport* reportOut, const TrackedFrameSink& sink,
                                 const TrackingProgress& progress) {
    const auto started = std::chrono::steady_clock::now();
    auto source = VideoSource::open(path, options.folderRateHz);
    if (!source) return source.error();
    auto tracker = LandmarkTracker::create(options);
    if (!tracker) return tracker.error();
    TrackingReport report;
    report.description = (*source)->description();
    LandmarkTrack track;
    track.labels = faceLandmarkNames();
    track.width = (*source)->width(), track.height = (*source)->height();
    track.fovDegrees = options.fovDegrees;
    std::vector<double> rows;  // frames x 136, grown as frames come
    VideoFrame frame;
    for (;;) {
        auto got = (*source)->next(frame);
        if (!got) return got.error();
        if (!*got) break;
        const std::optional<FaceLandmarks> points = tracker->next(frame);
        const size_t at = rows.size();
        rows.resize(at + 2 * kFaceLandmarkCount, std::numeric_limits<double>::quiet_NaN());
        if (points)
            for (int i = 0; i < kFaceLandmarkCount; ++i) rows[at + 2 * i] = (*points)(i, 0), rows[at + 2 * i + 1] = (*points)(i, 1);
        else ++report.withoutFace;
        track.times.push_back(frame.time);
        ++report.frames;
        if (sink)
            if (auto shown = sink(frame, points ? &*points : nullptr); !shown) return shown.error();
        if (progress) progress(report.frames, (*source)->frameCountHint());
    }
    report.detections = tracker->detections();
    report.corruptPackets = (*source)->corruptPackets();
    if (report.frames == 0) return makeError(ErrorCode::InvalidInput, quote(path) + ": no frame could be decoded");
    if (report.withoutFace == report.frames)
        return makeError(ErrorCode::InvalidInput,
                         quote(path) + ": no face found in any of its " + std::to_string(report.frames) +
                             " frames (dlib's detector wants a frontal face at least 80 pixels wide)" +
                             (report.corruptPackets > 0 ? "; " + std::to_string(report.corruptPackets) + " corrupt packet(s) skipped" : ""));
    track.points = Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(rows.data(), report.frames, 2 * kFaceLandmarkCount);
    track.rateHz = (*source)->rateHz() > 0 ? (*source)->rateHz() : rateOfTimes(track.times);
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (reportOut) *reportOut = report;
    return track;
}

}  // namespace fd::video
