#include <facedrive/capture/landmark_track.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <unordered_map>

#include <facedrive/core/atomic_file.h>
#include <facedrive/core/file_reading.h>
#include <facedrive/core/quoted_text.h>
#include <facedrive/core/text_parse.h>

namespace fd {
namespace {

constexpr const char* kMagic = "# facedrive landmarks v1";
constexpr int kMaxImageSide = 32768;

Error landmarkError(const std::string& name, int line, const std::string& problem) {
    return makeError(ErrorCode::InvalidInput, placeOf(name, line) + ": " + problem);
}

bool isMissingToken(std::string_view field) { return field.empty() || field == "nan" || field == "NaN" || field == "NAN" || field == "-nan"; }

/// "image=640x480 fov=28.6" after the magic words.
Result<void> parseFirstLine(std::string_view rest, LandmarkTrack& track, const std::string& name) {
    bool sized = false;
    for (std::string_view item : splitWhitespace(rest)) {
        const size_t eq = item.find('=');
        const std::string_view key = item.substr(0, eq), value = eq == std::string_view::npos ? std::string_view() : item.substr(eq + 1);
        if (key == "image") {
            const size_t x = value.find('x');
            if (x == std::string_view::npos || !parseInt(value.substr(0, x), track.width) || !parseInt(value.substr(x + 1), track.height))
                return landmarkError(name, 1, "image size " + quote(value) + " is not WIDTHxHEIGHT");
            if (track.width <= 0 || track.height <= 0 || track.width > kMaxImageSide || track.height > kMaxImageSide)
                return landmarkError(name, 1, "image size " + quote(value) + " is out of range (1 to 32768 pixels a side)");
            sized = true;
        } else if (key == "fov") {
            if (!parseDouble(value, track.fovDegrees) || !(track.fovDegrees > 0.0 && track.fovDegrees < 180.0))
                return landmarkError(name, 1, "field of view " + quote(value) + " is not an angle between 0 and 180 degrees");
        }  // other keys: written by a later version, ignored
    }
    if (!sized) return landmarkError(name, 1, "the first line gives no image=WIDTHxHEIGHT");
    return {};
}

}  // namespace

const std::vector<std::string>& faceLandmarkNames() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        const auto group = [&](const char* prefix, int count) {
            for (int i = 0; i < count; ++i) n.push_back(std::string(prefix) + "_" + std::to_string(i));
        };
        group("jaw", 17), group("right_brow", 5), group("left_brow", 5), group("nose_bridge", 4), group("nose_base", 5);
        group("right_eye", 6), group("left_eye", 6), group("outer_lip", 12), group("inner_lip", 8);
        return n;
    }();
    return names;
}

double rateOfTimes(const std::vector<double>& times) {
    if (times.size() < 2) return 0.0;
    const double rate = static_cast<double>(times.size() - 1) / (times.back() - times.front());
    return std::isfinite(rate) && rate > 0 ? rate : 0.0;
}

bool LandmarkTrack::missing(int frame, int point) const { return std::isnan(points(frame, 2 * point)) || std::isnan(points(frame, 2 * point + 1)); }

int LandmarkTrack::framesWithoutFace() const {
    int count = 0;
    for (int k = 0; k < frameCount(); ++k) {
        bool any = false;
        for (int p = 0; p < pointCount() && !any; ++p) any = !missing(k, p);
        count += any ? 0 : 1;
    }
    return count;
}

bool looksLikeLandmarkCsv(const std::string& text) { return text.rfind(kMagic, 0) == 0; }

Result<LandmarkTrack> parseLandmarkCsv(const std::string& text, const std::string& name) {
    LandmarkTrack track;
    if (!looksLikeLandmarkCsv(text)) return landmarkError(name, 1, "not a landmark file (its first line must start with \"" + std::string(kMagic) + "\")");
    std::istringstream stream(text);
    std::string lineText;
    std::getline(stream, lineText);
    if (auto first = parseFirstLine(std::string_view(lineText).substr(std::string_view(kMagic).size()), track, name); !first) return first.error();
    int line = 1, headerLine = 0;
    std::vector<std::string> header;
    std::vector<int> columnTarget;  // per column: 2 * point + axis, -1 frame, -2 time
    std::vector<double> values;     // frames x (2 * points), row by row
    while (std::getline(stream, lineText)) {
        ++line;
        const std::string_view content = trim(lineText);
        if (content.empty() || content.front() == '#') continue;
        std::vector<std::string_view> fields = splitFields(content, ',');
        for (auto& f : fields) f = trim(f);
        if (header.empty()) {
            headerLine = line;
            std::unordered_map<std::string, int> pointOfLabel;
            std::vector<int> axesSeen;
            bool frameSeen = false, timeSeen = false;
            for (std::string_view field : fields) {
                const std::string column(field);
                header.push_back(column);
                if (column == "frame" || column == "time_s") {
                    bool& seen = column == "frame" ? frameSeen : timeSeen;
                    if (seen) return landmarkError(name, line, "second " + quote(column) + " column");
                    seen = true;
                    columnTarget.push_back(column == "frame" ? -1 : -2);
                    continue;
                }
                const size_t us = column.rfind('_');
                const std::string axis = us == std::string::npos ? "" : column.substr(us + 1);
                const int a = axis == "x" ? 0 : axis == "y" ? 1 : -1;
                if (a < 0 || us == 0) return landmarkError(name, line, "column " + quote(column) + " is not <name>_x, <name>_y, frame or time_s");
                const std::string label = column.substr(0, us);
                const auto [known, added] = pointOfLabel.emplace(label, track.pointCount());
                if (added) track.labels.push_back(label), axesSeen.push_back(0);
                if (axesSeen[known->second] & (1 << a)) return landmarkError(name, line, "duplicate column " + quote(column));
                axesSeen[known->second] |= 1 << a;
                columnTarget.push_back(2 * known->second + a);
            }
            for (int p = 0; p < track.pointCount(); ++p)
                if (axesSeen[p] != 3) return landmarkError(name, line, "point " + quote(track.labels[p]) + " lacks its _x or _y column");
            if (track.labels.empty()) return landmarkError(name, line, "the header names no point columns");
            if (!timeSeen) return landmarkError(name, line, "the header has no time_s column");
            continue;
        }
        if (fields.size() != header.size())
            return landmarkError(name, line,
                                 "expected " + std::to_string(header.size()) + " fields (as in the header), found " + std::to_string(fields.size()));
        std::vector<double> row(static_cast<size_t>(2 * track.pointCount()), std::numeric_limits<double>::quiet_NaN());
        double time = 0.0;
        for (size_t c = 0; c < fields.size(); ++c) {
            const bool missing = isMissingToken(fields[c]);
            double value = std::numeric_limits<double>::quiet_NaN();
            if (!missing) {
                if (!parseDouble(fields[c], value))
                    return landmarkError(name, line, "column " + quote(header[c]) + ": " + quote(fields[c]) + " is not a number");
                if (!std::isfinite(value)) return landmarkError(name, line, "column " + quote(header[c]) + ": infinite value");
            }
            if (columnTarget[c] == -1) continue;  // frame numbers are for people; times order the rows
            if (columnTarget[c] == -2) {
                if (missing) return landmarkError(name, line, "column 'time_s' is empty");
                time = value;
                continue;
            }
            row[static_cast<size_t>(columnTarget[c])] = value;
        }
        if (!track.times.empty() && !(time > track.times.back()))
            return landmarkError(name, line, "time " + std::to_string(time) + " s does not come after the previous row's");
        for (int p = 0; p < track.pointCount(); ++p)  // a point with one coordinate missing is missing
            if (std::isnan(row[2 * p]) || std::isnan(row[2 * p + 1])) row[2 * p] = row[2 * p + 1] = std::numeric_limits<double>::quiet_NaN();
        track.times.push_back(time);
        values.insert(values.end(), row.begin(), row.end());
    }
    if (header.empty()) return landmarkError(name, line, "no header row");
    if (track.times.empty()) return landmarkError(name, headerLine, "header but no frames");
    track.points = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
        values.data(), static_cast<Eigen::Index>(track.times.size()), 2 * track.pointCount());
    track.rateHz = rateOfTimes(track.times);
    return track;
}

Result<LandmarkTrack> readLandmarkCsv(const std::string& path) {
    auto bytes = readWholeFile(path, "a landmark file");
    if (!bytes) return bytes.error();
    return parseLandmarkCsv(*bytes, path);
}

std::string formatLandmarkCsv(const LandmarkTrack& track) {
    std::ostringstream out;
    out << kMagic << " image=" << track.width << 'x' << track.height;
    if (track.fovDegrees > 0) out << " fov=" << track.fovDegrees;
    out << "\nframe,time_s";
    for (const std::string& label : track.labels) out << ',' << label << "_x," << label << "_y";
    out << '\n';
    char number[32];
    for (int k = 0; k < track.frameCount(); ++k) {
        std::snprintf(number, sizeof number, "%.6f", track.times[static_cast<size_t>(k)]);
        out << k << ',' << number;
        for (int c = 0; c < track.points.cols(); ++c) {
            out << ',';
            if (!std::isnan(track.points(k, c))) std::snprintf(number, sizeof number, "%.3f", track.points(k, c)), out << number;
        }
        out << '\n';
    }
    return out.str();
}

Result<void> writeLandmarkCsv(const LandmarkTrack& track, const std::string& path) { return writeFileAtomically(path, formatLandmarkCsv(track)); }

}  // namespace fd
