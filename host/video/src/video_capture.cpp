#include <facedrive/video/video_capture.h>

#include <fstream>

#include <facedrive/video/video_source.h>

namespace fd::video {

bool isVideoCapture(const std::string& path) {
    if (isVideoPath(path)) return true;
    std::ifstream in(path, std::ios::binary);
    std::string start(64, '\0');
    in.read(start.data(), static_cast<std::streamsize>(start.size()));
    start.resize(static_cast<size_t>(in.gcount()));
    return looksLikeLandmarkCsv(start);
}

Result<LandmarkTrack> readLandmarks(const std::string& path, const TrackingOptions& tracking, TrackingReport* report, const TrackingProgress& progress) {
    if (!isVideoPath(path)) return readLandmarkCsv(path);
    return trackVideo(path, tracking, report, {}, progress);
}

Result<VideoTake> videoCapture(const std::string& path, const RigRuntime& rig, const RigFile& rigFile, LiftOptions lift, CapturePlanOptions& plan,
                               const TrackingProgress& progress) {
    VideoTake take;
    TrackingReport report;
    auto track = readLandmarks(path, {}, &report, progress);
    if (!track) return track.error();
    take.track = std::move(*track);
    if (isVideoPath(path)) take.tracking = report;
    if (lift.neutralFrame == 0) {  // the default: the first frame, or the first with a face
        bool face = false;
        for (int p = 0; p < take.track.pointCount() && !face; ++p) face = !take.track.missing(0, p);
        if (!face) lift.neutralFrame = -1;
    }
    auto lifted = liftLandmarks(rig, take.track, lift, path);
    if (!lifted) return lifted.error();
    take.lifted = std::move(*lifted);
    take.lifted.markers.units = rigFile.units;
    plan.neutralFrame = take.lifted.neutralFrame;
    plan.captureUnits = rigFile.units;
    plan.stabilize.mode = StabilizationOptions::Mode::None;
    plan.retarget.mode = RetargetMode::None;
    return take;
}

}  // namespace fd::video
