#include "video_input.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include <facedrive/core/quoted_text.h>
#include "commands.h"

namespace fd::cli {

LiftOptions liftOptions(const DeformationArgs& args) {
    LiftOptions lift;
    lift.fovDegrees = args.fovDegrees;
    lift.contour = *parseContourLandmarks(args.contour);  // CLI11 has checked the name
    lift.neutralFrame = args.neutralFrame;
    lift.solve = args.blendshapes;  // the same regularisers as the markers' solve
    return lift;
}

video::TrackingProgress trackingBar() {
    return [](int done, long total) {
        if (done % 10 != 0 && done != total) return;
        const int width = 30, filled = total > 0 ? static_cast<int>(width * std::min(1.0, done / double(total))) : 0;
        std::fprintf(stderr, "\rtracking [%s%s] %d / %ld frames", std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(), done, total);
    };
}

Result<MarkerSet> videoMarkers(const std::string& path, const RigRuntime& rig, const RigFile& rigFile, const DeformationArgs& args, CapturePlanOptions& options,
                               bool chatty) {
    const bool terminal = chatty && ::isatty(STDERR_FILENO);
    auto take = video::videoCapture(path, rig, rigFile, liftOptions(args), options, terminal ? trackingBar() : video::TrackingProgress());
    if (terminal) std::fprintf(stderr, "\n");
    if (!take) return take.error();
    if (const auto& t = take->tracking) {
        if (chatty)
            std::fprintf(stderr, "tracked %s (%s): %d frames, %d without a face, in %.2f s (%.1f frames/s)\n", printable(path).c_str(), t->description.c_str(),
                         t->frames, t->withoutFace, t->seconds, t->frames / std::max(t->seconds, 1e-9));
        if (t->corruptPackets > 0) reportWarning(path + ": " + std::to_string(t->corruptPackets) + " corrupt packet(s) skipped");
    }
    if (take->lifted.framesWithoutFace > 0)
        reportWarning(path + ": " + std::to_string(take->lifted.framesWithoutFace) + " of " + std::to_string(take->track.frameCount()) +
                      " frames show no face: their features are missing");
    if (!args.headOut.empty())
        if (auto written = video::writeHeadMotion(*take, args.headOut); !written) return written.error();
    return std::move(take->lifted.markers);
}

}  // namespace fd::cli
