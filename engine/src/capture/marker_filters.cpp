#include <facedrive/capture/marker_filters.h>

#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include <facedrive/core/file_reading.h>
#include <facedrive/core/quoted_text.h>

namespace fd {

void smoothMarkers(MarkerSet& markers, int radius) {
    if (radius <= 0) return;
    const Eigen::MatrixXd original = markers.positions;
    for (int m = 0; m < markers.markerCount(); ++m)
        for (int k = 0; k < markers.frameCount(); ++k) {
            if (std::isnan(original(k, 3 * m))) continue;
            Eigen::RowVector3d sum = Eigen::RowVector3d::Zero();
            int count = 0;
            for (int j = std::max(0, k - radius); j <= std::min(markers.frameCount() - 1, k + radius); ++j)
                if (!std::isnan(original(j, 3 * m))) sum += original.block<1, 3>(j, 3 * m), ++count;
            markers.positions.block<1, 3>(k, 3 * m) = sum / count;
        }
}

Result<void> renameMarkers(MarkerSet& markers, const std::map<std::string, std::string>& map, const std::string& captureName) {
    for (auto& label : markers.labels)
        if (auto it = map.find(label); it != map.end()) label = it->second;
    for (size_t i = 0; i < markers.labels.size(); ++i)
        for (size_t j = i + 1; j < markers.labels.size(); ++j)
            if (markers.labels[i] == markers.labels[j])
                return makeError(ErrorCode::InvalidInput, captureName + ": after the label map, markers " + std::to_string(i + 1) + " and " +
                                                              std::to_string(j + 1) + " are both " + quote(markers.labels[i]) + "");
    return {};
}

Result<std::map<std::string, std::string>> readLabelMap(const std::string& path) {
    auto text = readWholeFile(path, "a label map");
    if (!text) return text.error();
    nlohmann::json json = nlohmann::json::parse(*text, nullptr, false);
    if (json.is_discarded() || !json.is_object())
        return makeError(ErrorCode::InvalidInput, path + ": a label map is a JSON object of \"capture label\": \"feature name\"");
    std::map<std::string, std::string> map;
    for (const auto& [from, to] : json.items()) {
        if (!to.is_string()) return makeError(ErrorCode::InvalidInput, path + ": label " + quote(from) + " maps to " + to.dump() + ", not a string");
        map[from] = to.get<std::string>();
    }
    return map;
}

FeatureFrames resampleFeatureFrames(const FeatureFrames& in, double inputHz, double outputHz) {
    FeatureFrames out;
    out.gaps = in.gaps;
    if (in.frameCount() == 0) return out;
    const double duration = (in.frameCount() - 1) / inputHz;
    const int count = static_cast<int>(std::floor(duration * outputHz + 1e-9)) + 1;
    for (int k = 0; k < count; ++k) {
        const double at = k / outputHz * inputHz;  // in input frames
        const int a = std::min(static_cast<int>(std::floor(at)), in.frameCount() - 1), b = std::min(a + 1, in.frameCount() - 1);
        const double w = at - a;
        // NaN (missing) in either frame stays NaN in the blend.
        out.positions.push_back(w == 0.0 ? in.positions[a] : Eigen::MatrixX3d((1.0 - w) * in.positions[a] + w * in.positions[b]));
    }
    return out;
}

}  // namespace fd
