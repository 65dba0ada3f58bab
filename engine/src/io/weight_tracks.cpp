#include <facedrive/io/weight_tracks.h>

#include <cmath>
#include <cstdio>

#include <facedrive/core/file_reading.h>
#include <facedrive/core/quoted_text.h>
#include <facedrive/core/text_parse.h>
#include <facedrive/io/gltf_mesh.h>

#include <facedrive/core/atomic_file.h>

namespace fd {
namespace {

/// A shape's name as a CSV field: quoted where it holds a comma, a quote or a line break.
std::string field(const std::string& name) {
    if (name.find_first_of(",\"\r\n") == std::string::npos) return name;
    std::string quoted = "\"";
    for (char c : name) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
}

}  // namespace

std::string formatWeightsCsv(const std::vector<std::string>& names, const std::vector<std::vector<float>>& weights, double rateHz) {
    std::string out = "frame,time_s";
    for (const std::string& name : names) out += "," + field(name);
    out += "\n";
    char number[32];
    for (size_t k = 0; k < weights.size(); ++k) {
        out += std::to_string(k) + ",";
        if (rateHz > 0) std::snprintf(number, sizeof number, "%.6f", k / rateHz), out += number;
        for (float w : weights[k]) std::snprintf(number, sizeof number, ",%.6g", w), out += number;
        out += "\n";
    }
    return out;
}

Result<WeightTrack> readWeightTrack(const std::string& path) {
    WeightTrack track;
    if (isGltfPath(path)) {
        auto gltf = readGltfMesh(path);
        if (!gltf) return gltf.error();
        if (!gltf->animation) return makeError(ErrorCode::InvalidInput, path + ": no animation of its morph targets' weights");
        track.names = gltf->targetNames;
        track.times = gltf->animation->times;
        track.weights = gltf->animation->weights;
        return track;
    }
    auto text = readWholeFile(path, "a weights CSV");
    if (!text) return text.error();
    std::vector<std::vector<double>> rows;
    int line = 0;
    bool timed = false;
    for (auto row : splitFields(*text, '\n')) {
        ++line;
        if (trim(row).empty()) continue;
        std::vector<std::string_view> fields = splitFields(row, ',');
        if (track.names.empty()) {
            if (fields.size() < 3 || trim(fields[0]) != "frame" || trim(fields[1]) != "time_s")
                return makeError(ErrorCode::InvalidInput, path + ":" + std::to_string(line) + ": a weights CSV starts frame,time_s,<shape>,...");
            for (size_t i = 2; i < fields.size(); ++i) track.names.emplace_back(trim(fields[i]));
            continue;
        }
        if (fields.size() != track.names.size() + 2)
            return makeError(ErrorCode::InvalidInput, path + ":" + std::to_string(line) + ": " + std::to_string(fields.size()) + " fields, the header has " +
                                                          std::to_string(track.names.size() + 2));
        double time = 0;
        timed = parseDouble(trim(fields[1]), time);
        if (timed) track.times.push_back(time);
        std::vector<double> w(track.names.size());
        for (size_t k = 0; k < w.size(); ++k)
            if (!parseDouble(trim(fields[k + 2]), w[k]) || !std::isfinite(w[k]))
                return makeError(ErrorCode::InvalidInput, path + ":" + std::to_string(line) + ": " + quote(fields[k + 2]) + " is not a weight");
        rows.push_back(std::move(w));
    }
    if (track.names.empty()) return makeError(ErrorCode::InvalidInput, path + ": empty (no header)");
    if (track.times.size() != rows.size()) track.times.clear();
    track.weights.resize(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(track.names.size()));
    for (size_t r = 0; r < rows.size(); ++r)
        for (size_t k = 0; k < rows[r].size(); ++k) track.weights(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(k)) = rows[r][k];
    return track;
}

Result<void> writeWeightsCsv(const std::string& path, const std::vector<std::string>& names, const std::vector<std::vector<float>>& weights, double rateHz) {
    return writeFileAtomically(path, formatWeightsCsv(names, weights, rateHz));
}

}  // namespace fd
