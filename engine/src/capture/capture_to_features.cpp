#include <facedrive/capture/capture_to_features.h>

#include <facedrive/capture/capture_stream.h>

#include <algorithm>

#include <facedrive/core/missing_samples.h>
#include <facedrive/core/quoted_text.h>
#include <facedrive/numerics/rigid_alignment.h>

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
    const int frames = capture.frameCount();
    if (options.neutralFrame < 0 || options.neutralFrame >= frames)
        return makeError(ErrorCode::InvalidInput, captureName + ": neutral frame " + std::to_string(options.neutralFrame) + " out of range (capture has " +
                                                      std::to_string(frames) + " frames)");
    // The rig's features in rig order and units, then the stabilisation markers that are
    // not features; gaps filled in both.
    std::vector<int> columns = match, stabilizers;  // stabilizers: rows of `columns`
    for (int m : options.stabilizeMarkers) {
        if (m < 0 || m >= capture.markerCount())
            return makeError(ErrorCode::InvalidInput, captureName + ": stabilisation marker " + std::to_string(m) + " out of range");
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
    auto stream = CaptureStream::create(rig, frameMarkers(options.neutralFrame), stabilizers, options.retarget,
                                        "the neutral frame " + std::to_string(options.neutralFrame));
    if (!stream) return prefixed(stream.error(), captureName + ": ");
    // The neutral frame's pose is the one a frame without its own keeps until one has.
    CaptureStream::Scratch scratch;
    Eigen::MatrixX3d target;
    if (auto neutral = stream->apply(frameMarkers(options.neutralFrame), target, scratch); !neutral) return prefixed(neutral.error(), captureName + ": ");
    for (int k = 0; k < frames; ++k) {
        if (auto applied = stream->apply(frameMarkers(k), target, scratch); !applied)
            return prefixed(applied.error(), captureName + ": frame " + std::to_string(k) + ": ");
        out.heldPoseFrames += scratch.heldPose;
        out.positions.push_back(target);
    }
    return out;
}

}  // namespace fd
