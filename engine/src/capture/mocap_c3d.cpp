#include <facedrive/capture/mocap_c3d.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <unordered_map>
#include <vector>

#include <facedrive/core/file_reading.h>
#include <facedrive/core/quoted_text.h>
#include <facedrive/core/text_parse.h>

namespace fd {
namespace {

enum class Processor { Intel = 84, Dec = 85, Mips = 86 };

/// Reads numbers in the file's processor format from a byte buffer.
struct Decoder {
    const std::string& bytes;
    Processor processor;

    bool has(size_t at, size_t n) const { return at + n <= bytes.size(); }
    uint8_t u8(size_t at) const { return static_cast<uint8_t>(bytes[at]); }
    int8_t i8(size_t at) const { return static_cast<int8_t>(bytes[at]); }
    uint16_t u16(size_t at) const {
        const uint16_t a = u8(at), b = u8(at + 1);
        return processor == Processor::Mips ? static_cast<uint16_t>(a << 8 | b) : static_cast<uint16_t>(b << 8 | a);
    }
    int16_t i16(size_t at) const { return static_cast<int16_t>(u16(at)); }
    float f32(size_t at) const {
        uint32_t bits = 0;
        if (processor == Processor::Mips) {
            for (int k = 0; k < 4; ++k) bits = bits << 8 | u8(at + k);
            return std::bit_cast<float>(bits);
        }
        for (int k = 3; k >= 0; --k) bits = bits << 8 | u8(at + k);
        if (processor == Processor::Intel) return std::bit_cast<float>(bits);
        // VAX F: the 16-bit halves are swapped relative to IEEE and the exponent bias is 2
        // higher (0.1m x 2^(e-128) against 1.m x 2^(e-127)): swap halves, divide by 4.
        const uint32_t swapped = (bits << 16) | (bits >> 16);
        if (((swapped >> 23) & 0xff) == 0) return 0.0f;
        return std::bit_cast<float>(swapped) / 4.0f;
    }
};

struct Parameter {
    int type = 0;  // -1 char, 1 byte, 2 int16, 4 float
    std::vector<int> dims;
    size_t data = 0;  // byte offset of the values
    size_t count() const {
        size_t n = 1;
        for (int d : dims) n *= static_cast<size_t>(d);
        return n;
    }
};

Error c3dError(const std::string& name, const std::string& problem) { return makeError(ErrorCode::InvalidInput, name + ": " + problem); }

std::string upper(std::string s) {
    for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return s;
}

std::string trimmed(const std::string& s) { return std::string(trim(s)); }

}  // namespace

Result<MarkerSet> parseC3d(const std::string& bytes, const std::string& name) {
    if (bytes.size() < 512) return c3dError(name, "truncated C3D header (" + std::to_string(bytes.size()) + " bytes, 512 needed)");
    if (static_cast<uint8_t>(bytes[1]) != 0x50) return c3dError(name, "not a C3D file (byte 2 is not 0x50)");
    const size_t parameterStart = (static_cast<uint8_t>(bytes[0]) - 1) * 512ull;
    if (bytes[0] == 0 || bytes.size() < parameterStart + 4)
        return c3dError(name, "truncated file: parameter section at block " + std::to_string(static_cast<uint8_t>(bytes[0])) + " is missing");
    const int processorByte = static_cast<uint8_t>(bytes[parameterStart + 3]);
    if (processorByte < 84 || processorByte > 86)
        return c3dError(name, "unknown processor type " + std::to_string(processorByte) + " in the parameter header (84 Intel, 85 DEC, 86 MIPS)");
    const Decoder d{bytes, static_cast<Processor>(processorByte)};

    // Header (words are 16-bit, 1-based in the C3D manual).
    int points = d.u16(2);
    const int analogPerFrame = d.u16(4);
    const int firstFrame = d.u16(6), lastFrame = d.u16(8);
    float scale = d.f32(12);
    int dataStart = d.u16(16);
    float rate = d.f32(20);
    long frames = lastFrame >= firstFrame ? lastFrame - firstFrame + 1 : 0;

    // Parameters, walked by their offsets (descriptions of any length, sections longer
    // than declared); stops at a zero offset or a zero name length.
    std::map<int, std::string> groupNames;
    std::map<std::string, Parameter> parameters;                             // "GROUP:NAME"
    std::vector<std::pair<int, std::pair<std::string, Parameter>>> pending;  // group id, name, parameter
    size_t at = parameterStart + 4;
    while (true) {
        if (!d.has(at, 2)) return c3dError(name, "truncated parameter section at byte " + std::to_string(at));
        const int nameLength = std::abs(d.i8(at));
        const int id = d.i8(at + 1);
        if (nameLength == 0) break;
        if (!d.has(at + 2, nameLength + 2)) return c3dError(name, "truncated parameter section at byte " + std::to_string(at));
        const std::string entryName = upper(bytes.substr(at + 2, nameLength));
        const size_t offsetAt = at + 2 + nameLength;
        const int offset = d.u16(offsetAt);
        if (id < 0) {
            groupNames[-id] = entryName;
        } else if (id > 0) {
            Parameter p;
            size_t q = offsetAt + 2;
            if (!d.has(q, 2)) return c3dError(name, "truncated parameter " + quote(entryName) + " at byte " + std::to_string(q));
            p.type = d.i8(q);
            const int dimCount = d.u8(q + 1);
            if (!d.has(q + 2, dimCount)) return c3dError(name, "truncated parameter " + quote(entryName) + " at byte " + std::to_string(q));
            for (int k = 0; k < dimCount; ++k) p.dims.push_back(d.u8(q + 2 + k));
            p.data = q + 2 + dimCount;
            if (p.type != -1 && p.type != 1 && p.type != 2 && p.type != 4)
                return c3dError(name, "parameter " + quote(entryName) + " has invalid type " + std::to_string(p.type) + " at byte " + std::to_string(q));
            if (!d.has(p.data, p.count() * std::abs(p.type)))
                return c3dError(name, "truncated parameter " + quote(entryName) + " data at byte " + std::to_string(p.data));
            pending.push_back({id, {entryName, p}});
        }
        if (offset == 0) break;
        at = offsetAt + offset;
    }
    for (auto& [group, entry] : pending)
        if (groupNames.count(group)) parameters[groupNames[group] + ":" + entry.first] = entry.second;

    auto number = [&](const std::string& key) -> std::optional<double> {
        auto it = parameters.find(key);
        if (it == parameters.end() || it->second.count() == 0) return std::nullopt;
        const Parameter& p = it->second;
        if (p.type == 2) return static_cast<double>(d.i16(p.data));
        if (p.type == 4) return static_cast<double>(d.f32(p.data));
        if (p.type == 1) return static_cast<double>(d.u8(p.data));
        return std::nullopt;
    };
    auto strings = [&](const std::string& key) {
        std::vector<std::string> out;
        auto it = parameters.find(key);
        if (it == parameters.end() || it->second.type != -1) return out;
        const Parameter& p = it->second;
        const int width = p.dims.empty() ? 0 : p.dims[0];
        const size_t count = p.dims.size() < 2 ? 1 : p.count() / static_cast<size_t>(std::max(1, width));
        for (size_t k = 0; k < count; ++k) out.push_back(trimmed(bytes.substr(p.data + k * width, width)));
        return out;
    };
    if (auto v = number("POINT:USED"); v && *v > 0) points = static_cast<int>(static_cast<uint16_t>(static_cast<int16_t>(*v)));
    if (auto v = number("POINT:SCALE"); v && *v != 0) scale = static_cast<float>(*v);
    if (auto v = number("POINT:RATE"); v && *v > 0) rate = static_cast<float>(*v);
    if (auto v = number("POINT:DATA_START"); v && *v > 0) dataStart = static_cast<int>(static_cast<uint16_t>(static_cast<int16_t>(*v)));
    if (auto it = parameters.find("POINT:FRAMES"); it != parameters.end()) {
        // Stored as int16 (often read as unsigned past 32767) or as a float.
        const auto v = number("POINT:FRAMES");
        if (v && *v != 0) frames = it->second.type == 2 ? static_cast<long>(static_cast<uint16_t>(static_cast<int16_t>(*v))) : static_cast<long>(*v);
    }
    if (dataStart <= 0) return c3dError(name, "no data start block in header or POINT:DATA_START");
    if (!(rate >= 0.0f) || !std::isfinite(rate)) return c3dError(name, "invalid frame rate " + std::to_string(rate));
    if (rate == 0.0f) return c3dError(name, "zero frame rate");

    MarkerSet m;
    m.rateHz = rate;
    m.firstFrame = firstFrame;
    std::vector<std::string> labels = strings("POINT:LABELS");
    for (int k = 2; static_cast<int>(labels.size()) < points; ++k) {
        const auto more = strings("POINT:LABELS" + std::to_string(k));
        if (more.empty()) break;
        labels.insert(labels.end(), more.begin(), more.end());
    }
    labels.resize(static_cast<size_t>(points));         // more labels than points: the first ones
    std::unordered_map<std::string, int> pointOfLabel;  // a hash, not markerIndex: up to 65535 points
    for (int i = 0; i < points; ++i) {
        std::string label = labels[i].empty() ? "Point" + std::to_string(i + 1) : labels[i];
        if (const auto [it, added] = pointOfLabel.emplace(label, i); !added)
            return c3dError(name,
                            "duplicate point label " + quote(label) + " (points " + std::to_string(it->second + 1) + " and " + std::to_string(i + 1) + ")");
        m.labels.push_back(label);
    }
    if (const auto units = strings("POINT:UNITS"); !units.empty()) {
        const std::string u = units[0];
        m.units = u == "mm" || u == "cm" || u == "m" ? u : "";
        if (m.units.empty() && !u.empty()) m.warnings.push_back("unknown POINT:UNITS " + quote(u) + "; give the capture's units");
    }
    // Up: POINT:Y_SCREEN where the file says (the axis a viewer draws upwards), else
    // the Z-up convention of motion-capture labs.
    m.upAxis = Eigen::Vector3d::UnitZ();
    if (const auto up = strings("POINT:Y_SCREEN");
        !up.empty() && up[0].size() == 2 && (up[0][0] == '+' || up[0][0] == '-') && up[0][1] >= 'X' && up[0][1] <= 'Z') {
        m.upAxis = Eigen::Vector3d::Zero();
        m.upAxis[up[0][1] - 'X'] = up[0][0] == '+' ? 1.0 : -1.0;
    }

    const bool isFloat = scale < 0.0f;
    const int word = isFloat ? 4 : 2;
    const size_t frameBytes = static_cast<size_t>(points) * 4 * word + static_cast<size_t>(analogPerFrame) * word;
    const size_t dataAt = (static_cast<size_t>(dataStart) - 1) * 512;
    const size_t available = bytes.size() > dataAt ? bytes.size() - dataAt : 0;
    long whole = frameBytes > 0 ? static_cast<long>(available / frameBytes) : 0;
    if (points > 0 && whole == 0) return c3dError(name, "no whole frame of point data (data start block " + std::to_string(dataStart) + ")");
    if (whole < frames) {
        m.warnings.push_back("point data holds " + std::to_string(whole) + " whole frames, the file declares " + std::to_string(frames) + "; read " +
                             std::to_string(whole));
        frames = whole;
    }
    const double pointScale = std::abs(scale);
    m.positions.resize(frames, 3 * points);
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    for (long k = 0; k < frames; ++k)
        for (int i = 0; i < points; ++i) {
            const size_t base = dataAt + k * frameBytes + static_cast<size_t>(i) * 4 * word;
            double xyz[3];
            double residual;
            if (isFloat) {
                for (int c = 0; c < 3; ++c) xyz[c] = d.f32(base + 4 * c);
                residual = d.f32(base + 12);
            } else {
                for (int c = 0; c < 3; ++c) xyz[c] = d.i16(base + 2 * c) * pointScale;
                residual = d.i16(base + 6);
            }
            const bool valid = residual >= 0.0 && std::isfinite(xyz[0]) && std::isfinite(xyz[1]) && std::isfinite(xyz[2]);
            for (int c = 0; c < 3; ++c) m.positions(k, 3 * i + c) = valid ? xyz[c] : kNaN;
        }
    return m;
}

Result<MarkerSet> readC3d(const std::string& path) {
    auto bytes = readWholeFile(path, "a C3D file");
    if (!bytes) return bytes.error();
    return parseC3d(*bytes, path);
}

}  // namespace fd
