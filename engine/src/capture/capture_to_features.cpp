#include <facedrive/capture/capture_to_features.h>

#include <algorithm>

#include <facedrive/core/missing_samples.h>
#include <facedrive/numerics/rigid_alignment.h>
#include <facedrive/core/quoted_text.h>

namespace fd {

Result<std::vector<int>> matchMarkersToFeatures(const RigRuntime& rig, const MarkerSet& capture, const std::string& captureName,
                                                std::vector<std::string>* unmatched) {
    std::vector<int> match;
    std::vector<bool> used(static_cast<size_t>(capture.markerCount()), false);
    for (const FeaturePoint& f : rig.features) {
        const int m = capture.markerIndex(f.name);
        if (m < 0) return makeError(ErrorCode::InvalidInput, captureName + ": no marker labelled " + quote(f.name) + " (a feature of the rig)");
        used[m] = true;
        match.push_back(m);
    }
    if (unmatched)
        for (int m = 0; m < capture.markerCount(); ++m)
            if (!used[m]) unmatched->push_back(capture.labels[m]);
    return match;
}

Result<FeatureFrames> captureToFeatures(const RigRuntime& rig, const MarkerSet& capture, const std::vector<int>& match, const CaptureOptions& options,
                                        const std::string& captureName) {
    const int n = rig.featureCount();
    const int frames = capture.frameCount();
    if (options.neutralFrame < 0 || options.neutralFrame >= frames)
        return makeError(ErrorCode::InvalidInput, captureName + ": neutral frame " + std::to_string(options.neutralFrame) + " out of range (capture has " +
                                                      std::to_string(frames) + " frames)");
    // The rig's features in rig order and units, then the stabilisation markers that are
    // not features; gaps filled in both.
    std::vector<int> columns = match, stabilizers;  // stabilizers: rows of `columns`
    for (int m : options.stabilizeMarkers) {
        if (m < 0 || m >= capture.markerCount()) return makeError(ErrorCode::InvalidInput, captureName + ": stabilisation marker " + std::to_string(m) + " out of range");
        auto at = std::find(columns.begin(), columns.end(), m);
        stabilizers.push_back(static_cast<int>(at - columns.begin()));
        if (at == columns.end()) columns.push_back(m);
    }
    const int columnCount = static_cast<int>(columns.size());
    MarkerSet markers;
    for (int m : columns) markers.labels.push_back(capture.labels[m]);
    markers.positions.resize(frames, 3 * columnCount);
    for (int i = 0; i < columnCount; ++i) markers.positions.middleCols(3 * i, 3) = options.unitScale * capture.positions.middleCols(3 * columns[i], 3);
    FeatureFrames out;
    out.gaps = fillShortGaps(markers, options.maxGapFrames);
    auto frameMarkers = [&](int k) {
        Eigen::MatrixX3d F(columnCount, 3);
        for (int i = 0; i < columnCount; ++i) F.row(i) = markers.positions.block<1, 3>(k, 3 * i);
        return F;
    };
    const bool toRest = options.retarget.mode == RetargetMode::None;
    // The rig's rest pose is the reference only when every stabiliser has one.
    const bool toRestPose = toRest && std::all_of(stabilizers.begin(), stabilizers.end(), [&](int i) { return i < n; });

    std::vector<Eigen::MatrixX3d> aligned(static_cast<size_t>(frames));
    for (int k = 0; k < frames; ++k) aligned[k] = frameMarkers(k);
    if (!stabilizers.empty()) {
        Eigen::MatrixX3d reference = aligned[options.neutralFrame];
        if (toRestPose) reference.topRows(n) = rig.featureRest;
        for (int k = 0; k < frames; ++k) {
            std::vector<int> usable;
            for (int i : stabilizers)
                if (!markers.missing(k, i) && (toRestPose || !markers.missing(options.neutralFrame, i))) usable.push_back(i);
            if (usable.size() < 3)
                return makeError(ErrorCode::InvalidInput, captureName + ": frame " + std::to_string(k) + ": only " + std::to_string(usable.size()) +
                                                              " of the stabilisation markers present, 3 needed");
            Eigen::MatrixX3d from(static_cast<Eigen::Index>(usable.size()), 3), to(from.rows(), 3);
            for (size_t u = 0; u < usable.size(); ++u) from.row(u) = aligned[k].row(usable[u]), to.row(u) = reference.row(usable[u]);
            auto pose = kabsch(from, to);
            if (!pose) return makeError(pose.error().code, captureName + ": frame " + std::to_string(k) + ": stabilisation markers: " + pose.error().message);
            for (int i = 0; i < columnCount; ++i) aligned[k].row(i) = pose->apply(aligned[k].row(i));
        }
    }
    for (auto& frame : aligned) frame.conservativeResize(n, 3);  // features only from here on
    if (!toRest)
        for (int i = 0; i < n; ++i)
            if (markers.missing(options.neutralFrame, i))
                return makeError(ErrorCode::InvalidInput, captureName + ": marker " + quote(rig.features[i].name) + " is missing in the neutral frame " +
                                                              std::to_string(options.neutralFrame) + " (retargeting trains on it; choose another with --neutral-frame)");
    const Eigen::MatrixX3d& neutral = aligned[options.neutralFrame];
    auto retargeter = Retargeter::create(toRest ? rig.featureRest : neutral, rig.featureRest, rig.featureGeodesics, options.retarget);
    if (!retargeter) return makeError(retargeter.error().code, captureName + ": " + retargeter.error().message);
    for (int k = 0; k < frames; ++k) {
        Eigen::MatrixX3d F = aligned[k];
        // Row i of the retargeting depends on marker i alone: park missing ones at neutral.
        for (int i = 0; i < n; ++i)
            if (markers.missing(k, i)) F.row(i) = toRest ? rig.featureRest.row(i) : neutral.row(i);
        Eigen::MatrixX3d target = retargeter->apply(F);
        for (int i = 0; i < n; ++i)
            if (markers.missing(k, i)) target.row(i).setConstant(kMissing);
        out.positions.push_back(std::move(target));
    }
    return out;
}

}  // namespace fd
