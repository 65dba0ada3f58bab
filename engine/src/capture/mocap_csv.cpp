#include <facedrive/capture/mocap_csv.h>

#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <unordered_map>

#include <facedrive/core/file_reading.h>
#include <facedrive/core/quoted_text.h>
#include <facedrive/core/text_parse.h>

namespace fd {
namespace {

Error csvError(const std::string& name, int line, const std::string& problem) {
    return makeError(ErrorCode::InvalidInput, placeOf(name, line) + ": " + problem);
}

bool isMissingToken(std::string_view field) { return field.empty() || field == "nan" || field == "NaN" || field == "NAN" || field == "-nan"; }

}  // namespace

Result<MarkerSet> parseMocapCsv(const std::string& text, const std::string& name) {
    std::istringstream stream(text);
    std::string lineText;
    int line = 0;
    std::vector<std::string> header;
    int headerLine = 0;
    int frameColumn = -1, timeColumn = -1;
    std::vector<std::pair<int, int>> columnTarget;  // per column: (marker, axis) or (-1, -1)
    MarkerSet markers;
    std::vector<std::vector<double>> rows;
    std::vector<double> times, frames;

    while (std::getline(stream, lineText)) {
        ++line;
        const std::string_view content = trim(lineText);
        if (content.empty() || content.front() == '#') continue;
        std::vector<std::string_view> fields = splitFields(content, ',');
        for (auto& f : fields) f = trim(f);
        if (header.empty()) {
            headerLine = line;
            std::map<std::string, std::array<bool, 3>> seen;
            std::unordered_map<std::string, int> markerOfLabel;
            for (size_t c = 0; c < fields.size(); ++c) {
                const std::string column(fields[c]);
                header.push_back(column);
                columnTarget.emplace_back(-1, -1);
                const bool isFrame = column == "frame" || column == "Frame";
                if (isFrame || column == "time_s" || column == "time" || column == "Time") {
                    int& index = isFrame ? frameColumn : timeColumn;
                    if (index >= 0) return csvError(name, line, "second " + std::string(isFrame ? "frame" : "time") + " column " + quote(column) + "");
                    index = static_cast<int>(c);
                    continue;
                }
                const size_t us = column.rfind('_');
                const std::string axis = us == std::string::npos ? "" : column.substr(us + 1);
                const int a = axis == "X" || axis == "x" ? 0 : axis == "Y" || axis == "y" ? 1 : axis == "Z" || axis == "z" ? 2 : -1;
                if (a < 0 || us == 0) return csvError(name, line, "column " + quote(column) + " is not <label>_X, <label>_Y, <label>_Z, frame or time_s");
                const std::string label = column.substr(0, us);
                const auto [known, added] = markerOfLabel.emplace(label, markers.markerCount());
                if (added) markers.labels.push_back(label);
                const int marker = known->second;
                if (seen[label][a]) return csvError(name, line, "duplicate column " + quote(column) + "");
                seen[label][a] = true;
                columnTarget.back() = {marker, a};
            }
            for (const auto& [label, axes] : seen)
                if (!(axes[0] && axes[1] && axes[2])) return csvError(name, line, "marker " + quote(label) + " lacks one of its _X, _Y, _Z columns");
            if (markers.labels.empty()) return csvError(name, line, "header names no marker columns");
            continue;
        }
        if (fields.size() != header.size())
            return csvError(name, line, "expected " + std::to_string(header.size()) + " fields (as in the header), found " + std::to_string(fields.size()));
        std::vector<double> row(static_cast<size_t>(3 * markers.markerCount()), std::numeric_limits<double>::quiet_NaN());
        for (size_t c = 0; c < fields.size(); ++c) {
            double value = std::numeric_limits<double>::quiet_NaN();
            const bool missing = isMissingToken(fields[c]);
            if (!missing) {
                if (!parseDouble(fields[c], value)) return csvError(name, line, "column " + quote(header[c]) + ": " + quote(fields[c]) + " is not a number");
                if (!std::isfinite(value)) return csvError(name, line, "column " + quote(header[c]) + ": infinite value");
            }
            if (static_cast<int>(c) == frameColumn || static_cast<int>(c) == timeColumn) {
                if (missing) return csvError(name, line, "column " + quote(header[c]) + " is empty");
                if (static_cast<int>(c) == frameColumn && std::abs(value) > 1e9)
                    return csvError(name, line, "frame number " + std::string(fields[c]) + " out of range");
                (static_cast<int>(c) == frameColumn ? frames : times).push_back(value);
                continue;
            }
            const auto [marker, axis] = columnTarget[c];
            row[3 * marker + axis] = value;
        }
        // A sample with any component missing is missing as a whole.
        for (int m = 0; m < markers.markerCount(); ++m)
            if (std::isnan(row[3 * m]) || std::isnan(row[3 * m + 1]) || std::isnan(row[3 * m + 2]))
                row[3 * m] = row[3 * m + 1] = row[3 * m + 2] = std::numeric_limits<double>::quiet_NaN();
        rows.push_back(std::move(row));
    }
    if (header.empty()) return makeError(ErrorCode::InvalidInput, name + ": empty file (no header row)");
    if (rows.empty()) return csvError(name, headerLine, "header but no frames");

    markers.positions.resize(static_cast<Eigen::Index>(rows.size()), 3 * markers.markerCount());
    for (size_t k = 0; k < rows.size(); ++k)
        for (size_t c = 0; c < rows[k].size(); ++c) markers.positions(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(c)) = rows[k][c];
    if (!frames.empty()) markers.firstFrame = static_cast<int>(std::lround(frames.front()));
    if (times.size() >= 2 && times.back() > times.front()) markers.rateHz = static_cast<double>(times.size() - 1) / (times.back() - times.front());
    if (!std::isfinite(markers.rateHz)) markers.rateHz = 0.0;  // times too close to tell a rate
    return markers;
}

Result<MarkerSet> readMocapCsv(const std::string& path) {
    auto bytes = readWholeFile(path, "a CSV file");
    if (!bytes) return bytes.error();
    return parseMocapCsv(*bytes, path);
}

std::string formatMocapCsv(const MarkerSet& markers) {
    std::ostringstream out;
    out.precision(17);  // round-trips doubles exactly
    out << "frame";
    if (markers.rateHz > 0) out << ",time_s";
    for (const auto& label : markers.labels) out << ',' << label << "_X," << label << "_Y," << label << "_Z";
    out << '\n';
    for (int k = 0; k < markers.frameCount(); ++k) {
        out << markers.firstFrame + k;
        if (markers.rateHz > 0) out << ',' << k / markers.rateHz;
        for (int m = 0; m < markers.markerCount(); ++m)
            for (int a = 0; a < 3; ++a) {
                out << ',';
                if (!markers.missing(k, m)) out << markers.positions(k, 3 * m + a);
            }
        out << '\n';
    }
    return out.str();
}

}  // namespace fd
