#include <facedrive/capture/capture_stream.h>

#include <algorithm>

#include <facedrive/core/missing_samples.h>
#include <facedrive/core/quoted_text.h>
#include <facedrive/numerics/rigid_alignment.h>

namespace fd {
namespace {

bool missingRow(const FrameMarkers& markers, int row) { return markers.row(row).hasNaN(); }

/// A refined pose is kept where the shapes leave at most this fraction (RMS) of the
/// features' motion in the head's frame.
constexpr double kExplainedBeyond = 0.1;

/// The expression a pose is refined with: the shapes' closest fit, unregularised (a
/// regulariser's pull on the weights would tilt the head).
const Eigen::VectorXd kNoPrevious;  // each frame's fit on its own

const BlendshapeSolveOptions kExpressionFit = [] {
    BlendshapeSolveOptions o;
    o.l2 = o.l1 = 0.0;
    return o;
}();

}  // namespace

Result<CaptureStream> CaptureStream::create(const RigRuntime& rig, const FrameMarkers& neutral, const std::vector<int>& stabilizers,
                                            const RetargetOptions& retarget, const std::string& neutralName) {
    const int n = rig.featureCount();
    if (neutral.rows() < n)
        return makeError(ErrorCode::InvalidInput,
                         neutralName + " has " + std::to_string(neutral.rows()) + " markers, the rig " + std::to_string(n) + " features");
    const bool toRest = retarget.mode == RetargetMode::None;
    Stabilizer stabilizer{stabilizers, neutral, false};
    // The rig's rest pose is the reference only when every stabiliser has one.
    stabilizer.toRestPose = toRest && std::all_of(stabilizers.begin(), stabilizers.end(), [&](int i) { return i < n; });
    if (stabilizer.toRestPose) stabilizer.reference.topRows(n) = rig.featureRest;
    if (stabilizer.toRestPose && !rig.blendshapes.empty()) stabilizer.basis = &rig.blendshapes, stabilizer.rest = &rig.featureRest;
    Scratch scratch;
    if (auto aligned = stabilizer.apply(neutral, n, scratch); !aligned) return prefixed(aligned.error(), neutralName + ": ");
    if (!toRest)
        for (int i = 0; i < n; ++i)
            if (missingRow(neutral, i))
                return makeOptionError(
                    ErrorCode::InvalidInput, "neutralFrame",
                    "marker " + quote(rig.features[i].name) + " is missing in " + neutralName + " (retargeting trains on it; choose another neutral frame)");
    const Eigen::MatrixX3d& source = toRest ? rig.featureRest : scratch.aligned;
    auto retargeter = Retargeter::create(source, rig.featureRest, rig.featureGeodesics, retarget);
    if (!retargeter) return retargeter.error();
    return CaptureStream(rig, std::move(stabilizer), std::move(*retargeter), source);
}

Result<void> CaptureStream::Stabilizer::apply(const FrameMarkers& markers, int featureCount, Scratch& scratch) const {
    Eigen::MatrixX3d& aligned = scratch.aligned;
    aligned = markers.topRows(featureCount);  // features only from here on
    scratch.heldPose = false;
    if (rows.empty()) return {};
    scratch.usable.clear();
    for (int i : rows)
        if (!missingRow(markers, i) && (toRestPose || !missingRow(reference, i))) scratch.usable.push_back(i);
    const auto k = static_cast<Eigen::Index>(scratch.usable.size());
    if (k >= 3) {
        scratch.from.resize(static_cast<Eigen::Index>(rows.size()), 3), scratch.to.resize(scratch.from.rows(), 3);
        for (Eigen::Index u = 0; u < k; ++u) scratch.from.row(u) = markers.row(scratch.usable[u]), scratch.to.row(u) = reference.row(scratch.usable[u]);
        auto pose = kabsch(scratch.from.topRows(k), scratch.to.topRows(k));
        if (pose) scratch.pose = *pose;
        else if (!scratch.pose) return prefixed(pose.error(), "stabilisation markers: ");
        scratch.heldPose = !pose;
        if (pose && basis)
            if (auto refined = refine(markers, featureCount, scratch); !refined) return refined.error();
    } else {
        if (!scratch.pose) return makeError(ErrorCode::InvalidInput, "only " + std::to_string(k) + " of the stabilisation markers present, 3 needed");
        scratch.heldPose = true;
    }
    for (Eigen::Index i = 0; i < aligned.rows(); ++i) aligned.row(i) = scratch.pose->apply(aligned.row(i));
    return {};
}

Result<void> CaptureStream::Stabilizer::refine(const FrameMarkers& markers, int featureCount, Scratch& scratch) const {
    const auto k = static_cast<Eigen::Index>(scratch.usable.size());
    const RigidTransform unrefined = *scratch.pose;
    double motion = 0;  // of the present features in the head's frame, under the last pose tried
    for (int round = 0; round <= kPoseRefinements; ++round) {
        // The expression the features show in the head's frame under this pose ...
        scratch.expressed = markers.topRows(featureCount);
        motion = 0;
        for (Eigen::Index i = 0; i < scratch.expressed.rows(); ++i)
            if (!missingRow(markers, static_cast<int>(i))) {
                scratch.expressed.row(i) = scratch.pose->apply(markers.row(i)) - rest->row(i);
                motion += scratch.expressed.row(i).squaredNorm();
            }
        if (auto solved = solveBlendshapeWeights(*basis, scratch.expressed, kExpressionFit, kNoPrevious, scratch.weights, scratch.blend); !solved)
            return solved.error();
        if (round == kPoseRefinements) break;
        // ... and the pose that puts the stabilisers where that expression has them.
        for (Eigen::Index u = 0; u < k; ++u) {
            const int i = scratch.usable[u];
            scratch.to.row(u) = reference.row(i) + (basis->featureDeltas.middleRows<3>(3 * i) * scratch.weights).transpose();
        }
        auto pose = kabsch(scratch.from.topRows(k), scratch.to.topRows(k));
        if (!pose) break;  // keep the last
        scratch.pose = *pose;
    }
    // Kept only where the shapes then explain the frame: a basis that cannot would lean the
    // head to take up what it misses.
    double left = 0;
    for (Eigen::Index i = 0; i < scratch.expressed.rows(); ++i)
        if (!missingRow(markers, static_cast<int>(i)))
            left += (scratch.expressed.row(i).transpose() - basis->featureDeltas.middleRows<3>(3 * i) * scratch.weights).squaredNorm();
    if (!(left <= kExplainedBeyond * kExplainedBeyond * motion)) scratch.pose = unrefined;
    return {};
}

Result<Eigen::MatrixX3d> CaptureStream::apply(const FrameMarkers& markers) const {
    Eigen::MatrixX3d target;
    Scratch scratch;
    if (auto applied = apply(markers, target, scratch); !applied) return applied.error();
    return target;
}

Result<void> CaptureStream::apply(const FrameMarkers& markers, Eigen::MatrixX3d& target, Scratch& scratch) const {
    const int n = m_rig->featureCount();
    if (auto aligned = m_stabilizer.apply(markers, n, scratch); !aligned) return aligned.error();
    Eigen::MatrixX3d& F = scratch.aligned;
    // Row i of the retargeting depends on marker i alone: park missing ones at neutral.
    for (int i = 0; i < n; ++i)
        if (missingRow(markers, i)) F.row(i) = m_neutral.row(i);
    m_retargeter.apply(F, target, scratch.kernel);
    for (int i = 0; i < n; ++i)
        if (missingRow(markers, i)) target.row(i).setConstant(kMissing);
    return {};
}

}  // namespace fd
