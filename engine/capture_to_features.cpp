#include "engine/capture_to_features.h"

namespace fd {

Result<std::vector<int>> matchMarkersToFeatures(const Rig& rig, const MarkerSet& capture, const std::string& captureName,
                                                std::vector<std::string>* unmatched) {
    std::vector<int> match;
    std::vector<bool> used(static_cast<size_t>(capture.markerCount()), false);
    for (const FeaturePoint& f : rig.features) {
        const int m = capture.markerIndex(f.name);
        if (m < 0) return makeError(ErrorCode::InvalidInput, captureName + ": no marker labelled '" + f.name + "' (a feature of the rig)");
        used[m] = true;
        match.push_back(m);
    }
    if (unmatched)
        for (int m = 0; m < capture.markerCount(); ++m)
            if (!used[m]) unmatched->push_back(capture.labels[m]);
    return match;
}

Result<std::vector<Eigen::MatrixX3d>> captureToFeatures(const Rig& rig, const MarkerSet& capture, const std::vector<int>& match,
                                                        const CaptureOptions& options, const std::string& captureName) {
    const int n = rig.featureCount();
    if (options.neutralFrame < 0 || options.neutralFrame >= capture.frameCount())
        return makeError(ErrorCode::InvalidInput, captureName + ": neutral frame " + std::to_string(options.neutralFrame) + " out of range (capture has " +
                                                      std::to_string(capture.frameCount()) + " frames)");
    auto frameMarkers = [&](int k) -> Result<Eigen::MatrixX3d> {
        Eigen::MatrixX3d F(n, 3);
        for (int i = 0; i < n; ++i) {
            if (capture.missing(k, match[i]))
                return makeError(ErrorCode::Unsupported, captureName + ": frame " + std::to_string(k) + ", marker '" + rig.features[i].name +
                                                             "': missing sample (gaps in captures are not supported yet)");
            F.row(i) = options.unitScale * capture.positions.block<1, 3>(k, 3 * match[i]);
        }
        return F;
    };
    auto neutral = frameMarkers(options.neutralFrame);
    if (!neutral) return neutral.error();
    auto retargeter = Retargeter::create(*neutral, rig.featureRest, rig.featureGeodesics, options.retarget);
    if (!retargeter) return makeError(retargeter.error().code, captureName + ": " + retargeter.error().message);
    std::vector<Eigen::MatrixX3d> frames;
    frames.reserve(static_cast<size_t>(capture.frameCount()));
    for (int k = 0; k < capture.frameCount(); ++k) {
        auto F = frameMarkers(k);
        if (!F) return F.error();
        frames.push_back(retargeter->apply(*F));
    }
    return frames;
}

}  // namespace fd
