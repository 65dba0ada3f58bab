#include <facedrive/capture/capture_stream.h>

#include <algorithm>

#include <facedrive/core/missing_samples.h>
#include <facedrive/core/quoted_text.h>
#include <facedrive/numerics/rigid_alignment.h>

namespace fd {
namespace {

bool missingRow(const FrameMarkers& markers, int row) { return markers.row(row).hasNaN(); }

}  // namespace

Result<CaptureStream> CaptureStream::create(const RigRuntime& rig, const FrameMarkers& neutral, const std::vector<int>& stabilizers,
                                            const RetargetOptions& retarget, const std::string& neutralName) {
    const int n = rig.featureCount();
    if (neutral.rows() < n) return makeError(ErrorCode::InvalidInput, neutralName + " has " + std::to_string(neutral.rows()) + " markers, the rig " + std::to_string(n) + " features");
    const bool toRest = retarget.mode == RetargetMode::None;
    Stabiliser stabiliser{stabilizers, neutral, false};
    // The rig's rest pose is the reference only when every stabiliser has one.
    stabiliser.toRestPose = toRest && std::all_of(stabilizers.begin(), stabilizers.end(), [&](int i) { return i < n; });
    if (stabiliser.toRestPose) stabiliser.reference.topRows(n) = rig.featureRest;
    auto aligned = stabiliser.apply(neutral, n);
    if (!aligned) return makeError(aligned.error().code, neutralName + ": " + aligned.error().message);
    if (!toRest)
        for (int i = 0; i < n; ++i)
            if (missingRow(neutral, i))
                return makeError(ErrorCode::InvalidInput, "marker " + quote(rig.features[i].name) + " is missing in " + neutralName +
                                                              " (retargeting trains on it; choose another with --neutral-frame)");
    const Eigen::MatrixX3d& source = toRest ? rig.featureRest : *aligned;
    auto retargeter = Retargeter::create(source, rig.featureRest, rig.featureGeodesics, retarget);
    if (!retargeter) return retargeter.error();
    return CaptureStream(rig, std::move(stabiliser), std::move(*retargeter), source);
}

Result<Eigen::MatrixX3d> CaptureStream::Stabiliser::apply(const FrameMarkers& markers, int featureCount) const {
    Eigen::MatrixX3d aligned = markers;
    if (!rows.empty()) {
        std::vector<int> usable;
        for (int i : rows)
            if (!missingRow(markers, i) && (toRestPose || !missingRow(reference, i))) usable.push_back(i);
        if (usable.size() < 3)
            return makeError(ErrorCode::InvalidInput, "only " + std::to_string(usable.size()) + " of the stabilisation markers present, 3 needed");
        Eigen::MatrixX3d from(static_cast<Eigen::Index>(usable.size()), 3), to(from.rows(), 3);
        for (size_t u = 0; u < usable.size(); ++u) from.row(u) = markers.row(usable[u]), to.row(u) = reference.row(usable[u]);
        auto pose = kabsch(from, to);
        if (!pose) return makeError(pose.error().code, "stabilisation markers: " + pose.error().message);
        for (Eigen::Index i = 0; i < aligned.rows(); ++i) aligned.row(i) = pose->apply(aligned.row(i));
    }
    aligned.conservativeResize(featureCount, 3);  // features only from here on
    return aligned;
}

Result<Eigen::MatrixX3d> CaptureStream::apply(const FrameMarkers& markers) const {
    auto aligned = m_stabiliser.apply(markers, m_rig->featureCount());
    if (!aligned) return aligned.error();
    const int n = m_rig->featureCount();
    Eigen::MatrixX3d F = *aligned;
    // Row i of the retargeting depends on marker i alone: park missing ones at neutral.
    for (int i = 0; i < n; ++i)
        if (missingRow(markers, i)) F.row(i) = m_neutral.row(i);
    Eigen::MatrixX3d target = m_retargeter.apply(F);
    for (int i = 0; i < n; ++i)
        if (missingRow(markers, i)) target.row(i).setConstant(kMissing);
    return target;
}

}  // namespace fd
