#include "live_video.h"

#include <cmath>
#include <limits>
#include <thread>

#include "video_input.h"

namespace fd::cli {

Result<LiveVideo> LiveVideo::open(const std::string& path, const RigRuntime& rig, const DeformationArgs& args) {
    LiveVideo live;
    live.m_path = path;
    auto source = video::VideoSource::open(path);
    if (!source) return source.error();
    live.m_source = std::move(*source);
    auto tracker = video::LandmarkTracker::create({});
    if (!tracker) return tracker.error();
    live.m_tracker = std::make_unique<video::LandmarkTracker>(std::move(*tracker));
    // The first frame with a face is the neutral one: live cannot wait for a later one.
    auto lifter = LandmarkLifter::create(rig, faceLandmarkNames(), live.m_source->width(), live.m_source->height(), 0.0, liftOptions(args), path);
    if (!lifter) return lifter.error();
    live.m_lifter = std::make_unique<LandmarkLifter>(std::move(*lifter));
    live.m_paced = !video::isCameraPath(path);
    live.m_rateHz = live.m_source->rateHz() > 0 ? live.m_source->rateHz() : 30.0;
    live.m_points.resize(2 * kFaceLandmarkCount);
    return live;
}

Result<bool> LiveVideo::next(MarkerFrame& out, Clock::time_point& arrival) {
    auto got = m_source->next(m_frame);
    if (!got) return got.error();
    if (!*got) return false;
    if (m_frame.index == 0) m_start = Clock::now();
    if (m_paced) std::this_thread::sleep_until(m_start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(m_frame.time)));
    arrival = Clock::now();
    m_points.setConstant(std::numeric_limits<double>::quiet_NaN());
    if (const auto face = m_tracker->next(m_frame))
        for (int i = 0; i < kFaceLandmarkCount; ++i) m_points(2 * i) = (*face)(i, 0), m_points(2 * i + 1) = (*face)(i, 1);
    auto lifted = m_lifter->lift(m_points, m_lifted);
    if (!lifted) return prefixed(lifted.error(), m_path + ": frame " + std::to_string(m_frame.index) + ": ");
    out.number = m_frame.index;
    out.markers.clear();
    const auto& labels = m_lifter->labels();
    for (size_t j = 0; j < labels.size(); ++j)
        if (!std::isnan(m_lifted.markers(static_cast<Eigen::Index>(j), 0)))
            out.markers.push_back({labels[j], static_cast<float>(m_lifted.markers(static_cast<Eigen::Index>(j), 0)),
                                   static_cast<float>(m_lifted.markers(static_cast<Eigen::Index>(j), 1)),
                                   static_cast<float>(m_lifted.markers(static_cast<Eigen::Index>(j), 2))});
    return true;
}

MarkerSet restFeatures(const RigRuntime& rig, const std::string& units) {
    MarkerSet rest;
    rest.units = units;
    rest.positions.resize(1, 3 * rig.featureCount());
    for (int f = 0; f < rig.featureCount(); ++f) {
        rest.labels.push_back(rig.features[f].name);
        rest.positions.block<1, 3>(0, 3 * f) = rig.featureRest.row(f);
    }
    return rest;
}

}  // namespace fd::cli
