#include <facedrive/toolkit/leave_one_out.h>

#include <algorithm>
#include <cmath>

#include <facedrive/core/missing_samples.h>
#include <facedrive/io/animation.h>
#include <facedrive/runtime/cpu_evaluator.h>

namespace fd::toolkit {
namespace {

/// Every frame's position of each feature's vertex, the take evaluated with the plan.
Result<std::vector<Eigen::MatrixX3d>> featureVertexTracks(const CapturePlan& plan, const MarkerSet& capture, const std::string& name) {
    auto take = plan.take(capture, name);
    if (!take) return take.error();
    const RigRuntime& rig = plan.rig();
    CpuEvaluator evaluator(rig.tables);
    FrameSolver solver = plan.solver(*take);
    std::vector<Eigen::MatrixX3d> tracks;
    auto stats = evaluateAnimation(solver, evaluator, take->frames, [&](const std::vector<float>& p) {
        Eigen::MatrixX3d at(rig.featureCount(), 3);
        for (int i = 0; i < rig.featureCount(); ++i)
            for (int c = 0; c < 3; ++c) at(i, c) = p[3 * static_cast<size_t>(rig.features[i].vertex) + c];
        tracks.push_back(std::move(at));
    });
    if (!stats) return stats.error();
    return tracks;
}

}  // namespace

Result<LeaveOneOutFigures> leaveOneOut(const CapturePlan& plan, const MarkerSet& capture, const std::string& name) {
    const RigRuntime& rig = plan.rig();
    auto seen = featureVertexTracks(plan, capture, name);
    if (!seen) return seen.error();
    LeaveOneOutFigures f;
    f.frames = static_cast<int>(seen->size());
    double error = 0.0, motion = 0.0, absolute = 0.0;
    long samples = 0;
    const int neutral = plan.options().neutralFrame;
    for (int i = 0; i < rig.featureCount(); ++i) {
        const std::string& label = rig.features[i].name;
        // The capture's own label for the feature (a label map renames capture labels).
        std::string column = label;
        for (const auto& [from, to] : plan.options().labelMap)
            if (to == label) column = from;
        const int m = capture.markerIndex(column);
        if (m < 0) return makeError(ErrorCode::InvalidInput, name + ": no marker " + column + " to leave out");
        MarkerSet without = capture;
        for (int k = 0; k < without.frameCount(); ++k)
            if (k != neutral) without.positions.block<1, 3>(k, 3 * m).setConstant(kMissing);
        auto left = featureVertexTracks(plan, without, name + " without " + column);
        if (!left) return left.error();
        if (left->size() != seen->size()) return makeError(ErrorCode::InvalidInput, name + ": the take without " + column + " has another length");
        double marker = 0.0;
        const Eigen::RowVector3d rest = rig.mesh.vertices.row(rig.features[i].vertex);
        for (size_t k = 0; k < seen->size(); ++k) {
            const double d = ((*left)[k].row(i) - (*seen)[k].row(i)).squaredNorm();
            marker += d, error += d, absolute += std::sqrt(d), ++samples;
            motion += ((*seen)[k].row(i) - rest).squaredNorm();
        }
        f.perMarker.emplace_back(label, std::sqrt(marker / std::max<size_t>(1, seen->size())));
    }
    f.unexplained = motion > 0 ? std::sqrt(error / motion) : 0.0;
    f.meanError = samples ? absolute / samples : 0.0;
    std::sort(f.perMarker.begin(), f.perMarker.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
    return f;
}

}  // namespace fd::toolkit
