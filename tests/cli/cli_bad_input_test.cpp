// The bad-input table: malformed files of every format the command line reads, each
// run through the real binary. Every case must exit 1 with a message naming the file,
// the place and the problem, and leave no output (nor a temporary) behind.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <functional>

#include "cli/cli_runner.h"
#include "support/c3d_writer.h"

namespace fd::test {
namespace {

namespace fs = std::filesystem;

/// A folder holding a valid face.obj, rig.json, capture.csv (and .trc) and demo.pc2,
/// which each case breaks in its own copy.
class BadInputFiles {
public:
    static const std::string& base() {
        static const std::string dir = [] {
            const std::string d = makeTempDir("bad_input_base");
            const auto demo = runFacedrive("demo --quiet --frames 6 --out " + d);
            EXPECT_EQ(demo.exitCode, 0) << demo.output;
            const auto trc = runFacedrive("convert " + d + "/capture.csv " + d + "/capture.trc");
            EXPECT_EQ(trc.exitCode, 0) << trc.output;
            return d;
        }();
        return dir;
    }
};

/// A small valid C3D (two markers, two frames): header 512 bytes, parameters 1024, data.
std::string validC3d() {
    C3dSpec spec;
    spec.labels = {"A", "B"};
    spec.points = 2;
    spec.frames = {{1, 2, 3, 0, 4, 5, 6, 0}, {1, 2, 3, 0, 4, 5, 6, 0}};
    return C3dWriter(spec).bytes();
}

std::string pc2Header(int32_t points, int32_t samples) {
    std::string h("POINTCACHE2\0", 12);
    const int32_t fields[5] = {1, points, 0, 0x3f800000, samples};  // start 0.0f, rate bits of 1.0f
    h.append(reinterpret_cast<const char*>(fields), sizeof fields);
    return h;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

/// One malformed input: `make` writes it into the case's folder and returns the
/// arguments; `message` must appear in the output.
struct BadCase {
    const char* name;
    std::function<std::string(const std::string& dir)> make;
    const char* message;
};

std::string animate(const std::string& d, const std::string& rig = "rig.json", const std::string& mocap = "capture.csv", const std::string& out = "out.pc2") {
    return "animate --rig " + d + "/" + rig + " --mocap " + d + "/" + mocap + " --out " + d + "/" + out;
}
std::string eval(const std::string& d, const std::string& truth) {
    return "eval --rig " + d + "/rig.json --mocap " + d + "/capture.csv --retarget spatial --method hybrid --truth " + d + "/" + truth;
}
std::string text(const std::string& d, const std::string& file) { return readText(d + "/" + file); }
void put(const std::string& d, const std::string& file, const std::string& bytes) { writeText(d + "/" + file, bytes); }

/// A capture file in its own format, animated: errors come from its reader.
std::function<std::string(const std::string&)> capture(const std::string& file, std::function<std::string(const std::string&)> bytes) {
    return [=](const std::string& d) {
        put(d, file, bytes(d));
        return animate(d, "rig.json", file);
    };
}

const BadCase kCases[] = {
    // Mesh (OBJ), reached through the rig.
    {"obj_empty",
     [](auto d) {
         put(d, "face.obj", "");
         return animate(d);
     },
     "face.obj: no vertices"},
    {"obj_two_vertex_face",
     [](auto d) {
         put(d, "face.obj", text(d, "face.obj") + "f 1 2\n");
         return animate(d);
     },
     "face needs at least 3 vertices"},
    {"obj_index_out_of_range",
     [](auto d) {
         put(d, "face.obj", text(d, "face.obj") + "f 1 2 999999\n");
         return animate(d);
     },
     "out of range"},
    {"obj_nan_vertex",
     [](auto d) {
         put(d, "face.obj", "v nan 0 0\n" + text(d, "face.obj"));
         return animate(d);
     },
     "face.obj:1: non-finite vertex coordinate"},
    {"obj_inf_vertex",
     [](auto d) {
         put(d, "face.obj", "v 0 inf 0\n" + text(d, "face.obj"));
         return animate(d);
     },
     "face.obj:1: non-finite vertex coordinate"},
    {"obj_not_a_number",
     [](auto d) {
         put(d, "face.obj", "v 0 zero 0\n" + text(d, "face.obj"));
         return animate(d);
     },
     "face.obj:1: invalid vertex coordinate 'zero'"},
    {"obj_is_a_directory",
     [](auto d) {
         fs::remove(d + "/face.obj");
         fs::create_directory(d + "/face.obj");
         return animate(d);
     },
     "face.obj: is a directory"},
    {"obj_degenerate",
     [](auto d) {
         put(d, "face.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
         return animate(d);
     },
     "face.obj:4: face (triangle 0): degenerate triangle"},
    // Rig JSON.
    {"rig_empty",
     [](auto d) {
         put(d, "rig.json", "");
         return animate(d);
     },
     "rig.json:1: invalid JSON"},
    {"rig_truncated",
     [](auto d) {
         const auto r = text(d, "rig.json");
         put(d, "rig.json", r.substr(0, r.size() / 2));
         return animate(d);
     },
     "syntax error while parsing"},
    {"rig_not_an_object",
     [](auto d) {
         put(d, "rig.json", "[1, 2]");
         return animate(d);
     },
     "top level must be a JSON object"},
    {"rig_negative_vertex",
     [](auto d) {
         put(d, "rig.json", replaced(text(d, "rig.json"), "\"ForeHead_M\": ", "\"ForeHead_M\": -"));
         return animate(d);
     },
     "feature 'ForeHead_M': vertex index must be a non-negative integer"},
    {"rig_duplicate_vertex",
     [](auto d) {
         const std::string r = text(d, "rig.json");
         const size_t at = r.find("\"ForeHead_M\": ") + 14;
         const std::string vertex = r.substr(at, r.find_first_of(",\n}", at) - at);
         put(d, "rig.json", replaced(r, "\"features\": {", "\"features\": {\"Twin\": " + vertex + ", "));
         return animate(d);
     },
     "(duplicate feature points)"},
    {"rig_bad_units",
     [](auto d) {
         put(d, "rig.json", replaced(text(d, "rig.json"), "\"units\": \"cm\"", "\"units\": \"inch\""));
         return animate(d);
     },
     "\"units\" must be"},
    {"rig_bad_alpha",
     [](auto d) {
         put(d, "rig.json", replaced(text(d, "rig.json"), "\"alpha\": 0.5", "\"alpha\": 7"));
         return animate(d);
     },
     "\"alpha\" must be a number in [0, 1]"},
    {"rig_second_alpha",
     [](auto d) {
         put(d, "rig.json", replaced(text(d, "rig.json"), "\"features\"", "\"alpha\": 7, \"features\""));
         return animate(d);
     },
     "duplicate key \"alpha\""},
    {"rig_duplicate_feature_name",
     [](auto d) {
         put(d, "rig.json", replaced(text(d, "rig.json"), "\"features\": {", "\"features\": {\"Chin_M\": 3, "));
         return animate(d);
     },
     "duplicate key \"Chin_M\""},
    {"rig_huge_number",
     [](auto d) {
         put(d, "rig.json", replaced(text(d, "rig.json"), "\"features\"", "\"alpha\": 1e999, \"features\""));
         return animate(d);
     },
     "number overflow"},
    {"rig_is_a_directory",
     [](auto d) {
         fs::create_directory(d + "/dir.json");
         return animate(d, "dir.json");
     },
     "dir.json: is a directory"},
    // CSV capture.
    {"csv_empty", capture("empty.csv", [](auto) { return std::string(); }), "empty.csv: empty file"},
    {"csv_duplicate_label", capture("dup.csv", [](auto d) { return replaced(text(d, "capture.csv"), "Chin_M_X", "ForeHead_M_X"); }),
     "duplicate column 'ForeHead_M_X'"},
    {"csv_short_row", capture("short.csv", [](auto d) { return text(d, "capture.csv") + "1,2,3\n"; }), "fields (as in the header)"},
    {"csv_is_a_directory",
     [](auto d) {
         fs::create_directory(d + "/dir.csv");
         return animate(d, "rig.json", "dir.csv");
     },
     "dir.csv: is a directory"},
    // TRC capture.
    {"trc_header_only",
     capture("cut.trc",
             [](auto d) {
                 const auto t = text(d, "capture.trc");
                 return t.substr(0, t.find('\n') + 1);
             }),
     "cut.trc:1: truncated TRC header"},
    {"trc_wrong_marker_count",
     capture("count.trc",
             [](auto d) {
                 const auto t = text(d, "capture.trc");
                 const size_t line3 = t.find('\n', t.find('\n') + 1) + 1;  // the values row of the header
                 std::string values = t.substr(line3, t.find('\n', line3) - line3);
                 std::vector<std::string> fields;
                 for (size_t s = 0, e; s <= values.size(); s = e + 1)
                     fields.push_back(values.substr(s, (e = std::min(values.find('\t', s), values.size())) - s));
                 fields[3] = "99999";  // NumMarkers
                 std::string joined;
                 for (size_t i = 0; i < fields.size(); ++i) joined += (i ? "\t" : "") + fields[i];
                 return t.substr(0, line3) + joined + t.substr(t.find('\n', line3));
             }),
     "NumMarkers says 99999"},
    // C3D capture, cut at each section boundary, with a wrong magic, and with absurd counts.
    {"c3d_empty", capture("e.c3d", [](auto) { return std::string(); }), "e.c3d: truncated C3D header (0 bytes"},
    {"c3d_cut_in_header", capture("h.c3d", [](auto) { return validC3d().substr(0, 300); }), "h.c3d: truncated C3D header (300 bytes"},
    {"c3d_header_only", capture("p.c3d", [](auto) { return validC3d().substr(0, 512); }), "p.c3d: truncated file: parameter section"},
    {"c3d_cut_in_parameters", capture("q.c3d", [](auto) { return validC3d().substr(0, 700); }), "q.c3d: no whole frame of point data"},
    {"c3d_no_data", capture("d.c3d", [](auto) { return validC3d().substr(0, 1536); }), "d.c3d: no whole frame of point data"},
    {"c3d_wrong_magic",
     capture("m.c3d",
             [](auto) {
                 std::string c = validC3d();
                 c[1] = 0x51;
                 return c;
             }),
     "m.c3d: not a C3D file"},
    // 65535 points in the header: POINT:USED governs, so the file reads and then lacks the rig's markers.
    {"c3d_absurd_header_points",
     capture("n.c3d",
             [](auto) {
                 std::string c = validC3d();
                 c[2] = c[3] = '\xff';
                 return c;
             }),
     "n.c3d: no marker labelled 'ForeHead_M'"},
    // PC2 truth for eval.
    {"pc2_empty",
     [](auto d) {
         put(d, "t.pc2", "");
         return eval(d, "t.pc2");
     },
     "t.pc2: truncated PC2 header"},
    {"pc2_header_cut",
     [](auto d) {
         put(d, "t.pc2", pc2Header(10, 1).substr(0, 20));
         return eval(d, "t.pc2");
     },
     "t.pc2: truncated PC2 header"},
    {"pc2_wrong_magic",
     [](auto d) {
         put(d, "t.pc2", "POINTCACHE3" + text(d, "demo.pc2").substr(11));
         return eval(d, "t.pc2");
     },
     "t.pc2: not a PC2 file"},
    {"pc2_data_cut",
     [](auto d) {
         const auto c = text(d, "demo.pc2");
         put(d, "t.pc2", c.substr(0, c.size() - 7));
         return eval(d, "t.pc2");
     },
     "t.pc2: PC2 data shorter than its header says"},
    {"pc2_absurd_counts",
     [](auto d) {
         put(d, "t.pc2", pc2Header(2147483647, 2147483647));
         return eval(d, "t.pc2");
     },
     "t.pc2: PC2 data shorter than its header says"},
    {"pc2_negative_count",
     [](auto d) {
         put(d, "t.pc2", pc2Header(-5, 1));
         return eval(d, "t.pc2");
     },
     "t.pc2: invalid PC2 header counts"},
    {"pc2_wrong_vertex_count",
     [](auto d) {
         std::string c = text(d, "demo.pc2");
         const int32_t fewer = 3;
         c.replace(16, 4, reinterpret_cast<const char*>(&fewer), 4);
         put(d, "t.pc2", c);
         return eval(d, "t.pc2");
     },
     "t.pc2: 3 points, the rig's mesh has "},
    // Label map.
    {"label_map_syntax",
     [](auto d) {
         put(d, "map.json", "{\"a\": ");
         return animate(d) + " --label-map " + d + "/map.json";
     },
     "map.json: a label map is a JSON object"},
    // Render inputs: a cache of another mesh, a cache that is not PC2, frames past the end, an output under a file.
    {"render_wrong_vertex_count",
     [](auto d) {
         put(d, "small.pc2", pc2Header(3, 1) + std::string(36, '\0'));
         return "render --rig " + d + "/rig.json --anim " + d + "/small.pc2 --out " + d + "/pictures";
     },
     "small.pc2: 3 points, the rig's mesh has "},
    {"render_not_a_cache", [](auto d) { return "render --rig " + d + "/rig.json --anim " + d + "/face.obj --out " + d + "/pictures"; },
     "face.obj: not a PC2 file (bad magic)"},
    {"render_frame_past_the_end", [](auto d) { return "render --rig " + d + "/rig.json --anim " + d + "/demo.pc2 --frames 0,6 --out " + d + "/pictures"; },
     "--frames: frame 6, the caches have 6"},
    {"render_out_under_a_file", [](auto d) { return "render --rig " + d + "/rig.json --anim " + d + "/demo.pc2 --out " + d + "/face.obj/pictures"; },
     "face.obj/pictures: cannot create the output folder"},
    // Unwritable outputs: a path under a regular file, a missing folder.
    {"out_under_a_file", [](auto d) { return animate(d, "rig.json", "capture.csv", "face.obj/out.pc2"); }, "face.obj/out.pc2: cannot open for writing"},
    {"out_in_missing_folder", [](auto d) { return animate(d, "rig.json", "capture.csv", "missing/out.pc2"); }, "missing/out.pc2: cannot open for writing"},
};

class CliBadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(CliBadInput, ExitsWithItsMessageAndWritesNothing) {
    const std::string dir = makeTempDir(std::string("bad_input_") + GetParam().name);
    for (const char* file : {"face.obj", "rig.json", "capture.csv", "capture.trc", "demo.pc2"})
        fs::copy_file(BadInputFiles::base() + "/" + file, dir + "/" + file, fs::copy_options::overwrite_existing);
    const auto before = [&] {
        std::vector<std::string> names;
        for (const auto& e : fs::recursive_directory_iterator(dir)) names.push_back(e.path().string());
        std::sort(names.begin(), names.end());
        return names;
    };
    const std::string args = GetParam().make(dir);
    const auto inputs = before();
    const auto run = runFacedrive(args);
    EXPECT_EQ(run.exitCode, 1) << args << "\n" << run.output;
    EXPECT_NE(run.output.find(GetParam().message), std::string::npos) << args << "\n" << run.output;
    EXPECT_EQ(before(), inputs) << "the failed run left files behind";
    fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Table, CliBadInput, ::testing::ValuesIn(kCases), [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace fd::test

namespace fd::test {
namespace {

/// No control byte but newline, no byte of invalid UTF-8 (a coarse check: any lead byte
/// 0x80-0xFF must start a well-formed sequence).
bool reachesTheTerminalSafely(const std::string& s) {
    for (size_t i = 0; i < s.size(); ++i) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        if ((c < 0x20 && c != '\n') || c == 0x7F) return false;
        if (c >= 0x80) {
            const size_t length = (c & 0xE0) == 0xC0 ? 2 : (c & 0xF0) == 0xE0 ? 3 : (c & 0xF8) == 0xF0 ? 4 : 0;
            if (length == 0 || i + length > s.size()) return false;
            for (size_t k = 1; k < length; ++k)
                if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return false;
            i += length - 1;
        }
    }
    return true;
}

TEST(CliQuotedInput, ABinaryFileReadAsACaptureNeverReachesTheTerminalRaw) {
    const std::string dir = makeTempDir("quoted_input");
    std::string bytes = "frame,\x1b]0;owned\x07\x1b[2J\xff\xfe_X,B_Y\n";
    for (int c = 0; c < 256; ++c) bytes += static_cast<char>(c);
    writeText(dir + "/binary.csv", bytes);
    for (const std::string args : {"info " + dir + "/binary.csv", "convert " + dir + "/binary.csv " + dir + "/out.trc",
                                   "rig --mesh " + BadInputFiles::base() + "/face.obj --mocap " + dir + "/binary.csv --out " + dir + "/rig.json"}) {
        const auto run = runFacedrive(args);
        EXPECT_EQ(run.exitCode, 1) << args;
        EXPECT_NE(run.output.find("binary.csv"), std::string::npos) << run.output;
        EXPECT_NE(run.output.find("\\x1B"), std::string::npos) << run.output;  // shown, escaped
        EXPECT_TRUE(reachesTheTerminalSafely(run.output)) << args << "\n" << run.output;
    }
    fs::remove_all(dir);
}

}  // namespace
}  // namespace fd::test
