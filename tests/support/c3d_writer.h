#pragma once
// A small C3D writer for the reader's tests: any processor, integer or float data, and
// knobs for the quirks real files have.
#include <bit>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace fd::test {

struct C3dSpec {
    int processor = 84;   // 84 Intel, 85 DEC, 86 MIPS
    bool floats = false;  // float data (negative scale) or scaled int16
    float scale = 0.1f;   // |POINT:SCALE|
    float rate = 100.0f;
    int firstFrame = 1;
    std::vector<std::string> labels;  // written to POINT:LABELS (and LABELS2 past splitAt)
    int points = 0;                   // POINT:USED (may be less than labels)
    int splitLabelsAt = 1000;         // labels from here on go to POINT:LABELS2
    std::string units = "mm";
    int labelWidth = 8;                      // bytes per label (real files use 4 to 32)
    std::vector<std::vector<float>> frames;  // per frame: x y z residual per point
    int declaredFrames = -1;                 // header last - first + 1; -1: frames.size()
    int dropDataBytes = 0;                   // cut this many bytes off the end of the file
    int descriptionLength = 3;               // odd lengths are allowed
};

class C3dWriter {
public:
    explicit C3dWriter(const C3dSpec& spec) : m_s(spec) {}

    std::string bytes() {
        std::string params;
        params += std::string{1, 0x50, 2, static_cast<char>(m_s.processor)};  // parameter header, 2 blocks
        group(params, "POINT", 1);
        parameter(params, "USED", 1, 2, {}, i16(static_cast<int16_t>(m_s.points)));
        parameter(params, "SCALE", 1, 4, {}, f32(m_s.floats ? -m_s.scale : m_s.scale));
        parameter(params, "RATE", 1, 4, {}, f32(m_s.rate));
        parameter(params, "DATA_START", 1, 2, {}, i16(4));
        std::vector<std::string> first(m_s.labels.begin(), m_s.labels.begin() + std::min<size_t>(m_s.labels.size(), m_s.splitLabelsAt));
        std::vector<std::string> second;
        if (m_s.labels.size() > static_cast<size_t>(m_s.splitLabelsAt)) second.assign(m_s.labels.begin() + m_s.splitLabelsAt, m_s.labels.end());
        labels(params, "LABELS", first);
        if (!second.empty()) labels(params, "LABELS2", second);
        parameter(params, "UNITS", 1, -1, {static_cast<uint8_t>(m_s.units.size())}, m_s.units, true);
        params.resize(2 * 512, '\0');  // two blocks; the last entry's offset is 0

        const int declared = m_s.declaredFrames >= 0 ? m_s.declaredFrames : static_cast<int>(m_s.frames.size());
        std::string header(512, '\0');
        header[0] = 2;
        header[1] = 0x50;
        put(header, 2, i16(static_cast<int16_t>(m_s.points)));
        put(header, 6, i16(static_cast<int16_t>(m_s.firstFrame)));
        put(header, 8, i16(static_cast<int16_t>(m_s.firstFrame + declared - 1)));
        put(header, 12, f32(m_s.floats ? -m_s.scale : m_s.scale));
        put(header, 16, i16(4));
        put(header, 20, f32(m_s.rate));

        std::string data;
        for (const auto& frame : m_s.frames)
            for (size_t v = 0; v < frame.size(); ++v) {
                const bool residual = v % 4 == 3;
                if (m_s.floats) data += f32(residual ? frame[v] : frame[v]);
                else data += i16(static_cast<int16_t>(residual ? frame[v] : std::lround(frame[v] / m_s.scale)));
            }
        data.resize((data.size() + 511) / 512 * 512, '\0');
        std::string file = header + params + data;
        file.resize(file.size() - std::min<size_t>(file.size(), static_cast<size_t>(m_s.dropDataBytes)));
        return file;
    }

private:
    bool big() const { return m_s.processor == 86; }
    std::string i16(int16_t v) const {
        const auto u = static_cast<uint16_t>(v);
        return big() ? std::string{static_cast<char>(u >> 8), static_cast<char>(u & 0xff)}
                     : std::string{static_cast<char>(u & 0xff), static_cast<char>(u >> 8)};
    }
    std::string f32(float v) const {
        uint32_t bits = std::bit_cast<uint32_t>(m_s.processor == 85 ? v * 4.0f : v);
        if (m_s.processor == 85 && v != 0.0f) bits = (bits << 16) | (bits >> 16);  // VAX F word order
        if (m_s.processor == 85 && v == 0.0f) bits = 0;
        std::string out(4, '\0');
        for (int k = 0; k < 4; ++k) out[big() ? 3 - k : k] = static_cast<char>((bits >> (8 * k)) & 0xff);
        return out;
    }
    static void put(std::string& s, size_t at, const std::string& v) { s.replace(at, v.size(), v); }
    void entry(std::string& out, const std::string& name, int id, const std::string& body, bool last) {
        out += static_cast<char>(name.size());
        out += static_cast<char>(id);
        out += name;
        const int offset = last ? 0 : static_cast<int>(2 + body.size());
        out += i16(static_cast<int16_t>(offset));
        out += body;
    }
    std::string description() const { return std::string(1, static_cast<char>(m_s.descriptionLength)) + std::string(m_s.descriptionLength, 'd'); }
    void group(std::string& out, const std::string& name, int id) { entry(out, name, -id, description(), false); }
    void parameter(std::string& out, const std::string& name, int group, int type, std::vector<uint8_t> dims, const std::string& data, bool last = false) {
        std::string body;
        body += static_cast<char>(type);
        body += static_cast<char>(dims.size());
        for (uint8_t d : dims) body += static_cast<char>(d);
        body += data;
        body += description();
        entry(out, name, group, body, last);
    }
    void labels(std::string& out, const std::string& name, const std::vector<std::string>& values) {
        const uint8_t width = static_cast<uint8_t>(m_s.labelWidth);
        std::string data;
        for (const auto& v : values) data += (v + std::string(width, ' ')).substr(0, width);
        parameter(out, name, 1, -1, {width, static_cast<uint8_t>(values.size())}, data);
    }
    C3dSpec m_s;
};

}  // namespace fd::test
