#include "video_capture.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>

#include <facedrive/core/quoted_text.h>
#include <facedrive/video/landmark_tracking.h>
#include <facedrive/video/video_source.h>
#include "commands.h"

namespace fd::cli {

bool isVideoCapture(const std::string& path) {
    if (video::isVideoPath(path)) return true;
    std::ifstream in(path, std::ios::binary);
    std::string start(64, '\0');
    in.read(start.data(), static_cast<std::streamsize>(start.size()));
    start.resize(static_cast<size_t>(in.gcount()));
    return looksLikeLandmarkCsv(start);
}

Result<LandmarkTrack> landmarksOf(const std::string& path, bool chatty) {
    if (!video::isVideoPath(path)) return readLandmarkCsv(path);
    video::TrackingProgress progress;
    if (chatty && ::isatty(STDERR_FILENO))
        progress = [](int done, long total) {
            if (done % 10 == 0) std::fprintf(stderr, total > 0 ? "\rtracking frame %d / %ld" : "\rtracking frame %d", done, total);
        };
    video::TrackingReport report;
    auto track = video::trackVideo(path, {}, &report, {}, progress);
    if (progress) std::fprintf(stderr, "\n");
    if (!track) return track.error();
    if (chatty)
        std::fprintf(stderr, "tracked %s (%s): %d frames, %d without a face, in %.2f s (%.1f frames/s)\n", printable(path).c_str(), report.description.c_str(),
                     report.frames, report.withoutFace, report.seconds, report.frames / std::max(report.seconds, 1e-9));
    if (report.corruptPackets > 0) reportWarning(path + ": " + std::to_string(report.corruptPackets) + " corrupt packet(s) skipped");
    return track;
}

Result<LiftedTake> videoCapture(const std::string& path, const RigRuntime& rig, const RigFile& rigFile, const DeformationArgs& args,
                                CapturePlanOptions& options, bool chatty) {
    auto track = landmarksOf(path, chatty);
    if (!track) return track.error();
    LiftOptions lift;
    lift.fovDegrees = args.fovDegrees;
    lift.solve = args.blendshapes;  // the same regularisers as the markers' solve
    lift.contour = args.contour == "fixed" ? ContourLandmarks::Fixed : ContourLandmarks::Exclude;
    // The neutral frame as given; the default (0) falls to the first frame with a face.
    lift.neutralFrame = args.neutralFrame;
    if (args.neutralFrame == 0 && track->framesWithoutFace() > 0) {
        bool face = false;
        for (int p = 0; p < track->pointCount() && !face; ++p) face = !track->missing(0, p);
        if (!face) lift.neutralFrame = -1;
    }
    auto lifted = liftLandmarks(rig, *track, lift, path);
    if (!lifted) return lifted.error();
    lifted->markers.units = rigFile.units;
    options.neutralFrame = lifted->neutralFrame;
    options.captureUnits = rigFile.units;
    options.stabilize.mode = StabilizationOptions::Mode::None;
    options.retarget.mode = RetargetMode::None;
    if (lifted->framesWithoutFace > 0)
        reportWarning(path + ": " + std::to_string(lifted->framesWithoutFace) + " of " + std::to_string(track->frameCount()) +
                      " frames show no face: their features are missing");
    return lifted;
}

}  // namespace fd::cli
