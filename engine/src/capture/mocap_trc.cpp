#include <facedrive/capture/mocap_trc.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <unordered_set>
#include <vector>

#include <facedrive/core/file_reading.h>
#include <facedrive/core/quoted_text.h>
#include <facedrive/core/text_parse.h>

namespace fd {
namespace {

Error trcError(const std::string& name, int line, const std::string& problem) {
    return makeError(ErrorCode::InvalidInput, placeOf(name, line) + ": " + problem);
}

}  // namespace

Result<MarkerSet> parseTrc(const std::string& text, const std::string& name) {
    std::istringstream stream(text);
    std::vector<std::string> lines;
    for (std::string l; std::getline(stream, l);) lines.push_back(l);
    if (lines.empty()) return makeError(ErrorCode::InvalidInput, name + ": empty file");
    if (lines[0].rfind("PathFileType", 0) != 0) return trcError(name, 1, "not a TRC file (no PathFileType line)");
    if (lines.size() < 5) return trcError(name, static_cast<int>(lines.size()), "truncated TRC header (5 header lines expected)");
    const auto keys = splitFields(trim(lines[1]), '\t'), values = splitFields(trim(lines[2]), '\t');
    MarkerSet m;
    int declaredMarkers = -1;
    for (size_t k = 0; k < keys.size() && k < values.size(); ++k) {
        const std::string key(trim(keys[k])), value(trim(values[k]));
        double v = 0;
        if (key == "DataRate") {
            if (!parseDouble(value, v) || !std::isfinite(v) || v <= 0) return trcError(name, 3, "DataRate " + quote(value) + " is not a positive number");
            m.rateHz = v;
        } else if (key == "NumMarkers") {
            if (!parseInt(value, declaredMarkers) || declaredMarkers < 0) return trcError(name, 3, "NumMarkers " + quote(value) + " is not a count");
        } else if (key == "Units") {
            m.units = value == "mm" || value == "cm" || value == "m" ? value : "";
            if (m.units.empty()) return trcError(name, 3, "unknown Units " + quote(value) + " (mm, cm or m)");
        }
    }
    // Marker names sit in every third column from the third on.
    const auto names = splitFields(lines[3], '\t');
    std::unordered_set<std::string> seen;  // a hash, not markerIndex: a name row can be long
    for (size_t c = 2; c < names.size(); c += 3) {
        const std::string label(trim(names[c]));
        if (label.empty()) continue;
        if (!seen.insert(label).second) return trcError(name, 4, "duplicate marker " + quote(label) + "");
        m.labels.push_back(label);
    }
    if (declaredMarkers >= 0 && declaredMarkers != m.markerCount())
        return trcError(name, 4, "NumMarkers says " + std::to_string(declaredMarkers) + ", the name row has " + std::to_string(m.markerCount()));
    if (m.labels.empty()) return trcError(name, 4, "no marker names");
    std::vector<std::vector<double>> rows;
    bool first = true;
    for (size_t l = 5; l < lines.size(); ++l) {
        const std::string_view content = trim(lines[l]);
        if (content.empty()) continue;
        const auto fields = splitFields(lines[l], '\t');
        const int line = static_cast<int>(l) + 1;
        if (fields.size() > 2 + 3 * m.labels.size() + 1)
            return trcError(name, line, "more fields than Frame#, Time and 3 per marker (" + std::to_string(fields.size()) + ")");
        std::vector<double> row(3 * m.labels.size(), std::numeric_limits<double>::quiet_NaN());
        int frame = 0;
        if (fields.empty() || !parseInt(trim(fields[0]), frame))
            return trcError(name, line, "Frame# " + quote(fields.empty() ? std::string_view{} : trim(fields[0])) + " is not a frame number");
        if (first) m.firstFrame = frame, first = false;
        for (size_t c = 2; c < fields.size() && c - 2 < row.size(); ++c) {
            const std::string_view f = trim(fields[c]);
            if (f.empty() || f == "nan" || f == "NaN") continue;
            double v = 0;
            if (!parseDouble(f, v)) return trcError(name, line, "column " + std::to_string(c + 1) + ": " + quote(f) + " is not a number");
            if (!std::isfinite(v)) return trcError(name, line, "column " + std::to_string(c + 1) + ": infinite value");
            row[c - 2] = v;
        }
        for (size_t i = 0; i < m.labels.size(); ++i)
            if (std::isnan(row[3 * i]) || std::isnan(row[3 * i + 1]) || std::isnan(row[3 * i + 2]))
                row[3 * i] = row[3 * i + 1] = row[3 * i + 2] = std::numeric_limits<double>::quiet_NaN();
        rows.push_back(std::move(row));
    }
    if (rows.empty()) return trcError(name, static_cast<int>(lines.size()), "header but no frames");
    m.positions.resize(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(3 * m.labels.size()));
    for (size_t k = 0; k < rows.size(); ++k)
        for (size_t c = 0; c < rows[k].size(); ++c) m.positions(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(c)) = rows[k][c];
    return m;
}

Result<MarkerSet> readTrc(const std::string& path) {
    auto bytes = readWholeFile(path, "a TRC file");
    if (!bytes) return bytes.error();
    return parseTrc(*bytes, path);
}

std::string formatTrc(const MarkerSet& m, const std::string& fileName) {
    std::ostringstream out;
    out.precision(17);
    const double rate = m.rateHz > 0 ? m.rateHz : 1.0;
    const std::string units = m.units.empty() ? "mm" : m.units;
    out << "PathFileType\t4\t(X/Y/Z)\t" << fileName << "\n"
        << "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames\n"
        << rate << '\t' << rate << '\t' << m.frameCount() << '\t' << m.markerCount() << '\t' << units << '\t' << rate << '\t' << m.firstFrame << '\t'
        << m.frameCount() << "\nFrame#\tTime";
    for (const auto& label : m.labels) out << '\t' << label << "\t\t";
    out << "\n\t";
    for (int i = 1; i <= m.markerCount(); ++i) out << "\tX" << i << "\tY" << i << "\tZ" << i;
    out << "\n\n";
    for (int k = 0; k < m.frameCount(); ++k) {
        out << m.firstFrame + k << '\t' << k / rate;
        for (int i = 0; i < m.markerCount(); ++i)
            for (int c = 0; c < 3; ++c) {
                out << '\t';
                if (!m.missing(k, i)) out << m.positions(k, 3 * i + c);
            }
        out << '\n';
    }
    return out.str();
}

}  // namespace fd
