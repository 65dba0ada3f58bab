#include <facedrive/video/video_capture.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>

#include <facedrive/core/atomic_file.h>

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
    if (lift.neutralFrame == 0) lift.neutralFrame = -1;  // the default, frame 0, is the first with a face where it has none
    auto lifted = liftLandmarks(rig, take.track, lift, path);
    if (!lifted) return lifted.error();
    take.lifted = std::move(*lifted);
    take.lifted.markers.units = rigFile.units;
    planForVideo(plan, rigFile);
    plan.neutralFrame = take.lifted.neutralFrame;
    return take;
}

void planForVideo(CapturePlanOptions& plan, const RigFile& rigFile) {
    plan.captureUnits = rigFile.units;
    plan.stabilize.mode = StabilizationOptions::Mode::None;
    plan.retarget.mode = RetargetMode::None;
    plan.neutralFrame = 0;
}

Result<void> writeHeadMotion(const VideoTake& take, const std::string& path) {
    const LiftedTake& lifted = take.lifted;
    const Eigen::Isometry3d& neutral = lifted.poses[static_cast<size_t>(lifted.neutralFrame)];
    std::string text = "frame,time_s,yaw_deg,pitch_deg,roll_deg,x,y,z\n";
    char line[256];
    const double degrees = 180.0 / std::numbers::pi;
    for (size_t k = 0; k < lifted.poses.size(); ++k) {
        const Eigen::Isometry3d& pose = lifted.poses[k];
        const double time = k < take.track.times.size() ? take.track.times[k] : 0.0;
        if (!pose.translation().allFinite()) {
            std::snprintf(line, sizeof line, "%zu,%.6f,,,,,,\n", k, time);
        } else {
            const Eigen::Matrix3d R = pose.linear() * neutral.linear().transpose();  // R = Ry(yaw) Rx(pitch) Rz(roll)
            const Eigen::Vector3d t = pose.translation() - neutral.translation();
            std::snprintf(line, sizeof line, "%zu,%.6f,%.4f,%.4f,%.4f,%.6g,%.6g,%.6g\n", k, time, std::atan2(R(0, 2), R(2, 2)) * degrees,
                          std::asin(std::clamp(-R(1, 2), -1.0, 1.0)) * degrees, std::atan2(R(1, 0), R(1, 1)) * degrees, t.x(), t.y(), t.z());
        }
        text += line;
    }
    return writeFileAtomically(path, text);
}

}  // namespace fd::video
