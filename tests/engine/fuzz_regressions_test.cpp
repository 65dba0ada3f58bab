// Every input the fuzzers (scripts/fuzz.sh) found crashing or hanging a reader, kept
// under tests/fuzz_regressions/<harness>/: each must now give its clear error.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <facedrive/capture/mocap_c3d.h>
#include <facedrive/capture/mocap_csv.h>
#include <facedrive/core/file_reading.h>
#include <facedrive/io/gltf_mesh.h>
#include <facedrive/io/point_cache.h>
#include <facedrive/io/rig_file.h>

namespace fd {
namespace {

struct Finding {
    const char* file;      ///< under tests/fuzz_regressions/
    const char* expected;  ///< part of the error message
};

std::string errorOf(const std::string& harness, const std::string& bytes) {
    const std::string name = "input";
    if (harness == "c3d") {
        auto r = parseC3d(bytes, name);
        return r.ok() ? "parsed" : r.error().message;
    }
    if (harness == "csv") {
        auto r = parseMocapCsv(bytes, name);
        return r.ok() ? "parsed" : r.error().message;
    }
    if (harness == "rig_json") {
        auto r = parseRigFile(bytes, name);
        return r.ok() ? "parsed" : r.error().message;
    }
    if (harness == "gltf") {  // the reader takes a path: the bytes in a file whose path the message then starts with
        const std::string path = (std::filesystem::temp_directory_path() / ("facedrive_fuzz_finding_" + std::to_string(::getpid()) + ".glb")).string();
        std::ofstream(path, std::ios::binary) << bytes;
        auto r = readGltfMesh(path);
        std::filesystem::remove(path);
        if (r.ok()) return "parsed";
        std::string message = r.error().message;
        return message.rfind(path, 0) == 0 ? name + message.substr(path.size()) : message;
    }
    if (harness == "pc2") {
        auto r = parsePointCache(bytes, name);
        return r.ok() ? "parsed" : r.error().message;
    }
    return "no reader for " + harness;
}

class FuzzFinding : public ::testing::TestWithParam<Finding> {};

TEST_P(FuzzFinding, GivesItsError) {
    const std::string file = GetParam().file;
    auto bytes = readWholeFile(std::string(FACEDRIVE_FUZZ_REGRESSIONS) + "/" + file, "a fuzz finding");
    ASSERT_TRUE(bytes.ok()) << bytes.error().message;
    const std::string message = errorOf(file.substr(0, file.find('/')), *bytes);
    EXPECT_EQ(message.rfind("input", 0), 0u) << message;  // names the input first
    EXPECT_NE(message.find(GetParam().expected), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(Fuzz, FuzzFinding,
                         ::testing::Values(
                             // 65535 points, quadratic duplicate-label search: minutes per file before.
                             Finding{"c3d/timeout-bab3b90e4dc785b6477efb881e87302ed922e716", "no whole frame of point data"},
                             // Two "frame" columns: the first one was taken for a marker column, index -1.
                             Finding{"csv/crash-81f6fac2acd480a4a383ce12c7cfe2ce3ae756ec", "second frame column 'frame'"},
                             // A number too large for a double: nlohmann's out_of_range escaped as an exception.
                             Finding{"rig_json/crash-830d2ab1c0ba80ee4d91a742d4439992ec3d01cf", "number overflow"},
                             // A feature named "": accepted, and no marker label can match it.
                             Finding{"rig_json/crash-75b23583c253062074d2fab1b8f0bf413ea0e396", "a feature with an empty name"},
                             // A node naming a mesh the file does not have: read past the meshes (UBSan: a null reference).
                             Finding{"gltf/crash-e24d7da3d8e2d167f439fa3eaa9eac92bf42d1fb", "no mesh with triangles in its scene"}),
                         [](const auto& info) { return "finding_" + std::to_string(info.index); });

TEST(FuzzFinding, Pc2CountsWhoseProductOverflowsAreShortData) {
    // 2^31-1 points x 2^31-1 samples x 12 bytes wraps 64 bits; found reading the code.
    std::string bytes("POINTCACHE2\0", 12);
    const int32_t header[5] = {1, 2147483647, 0, 0, 2147483647};
    bytes.append(reinterpret_cast<const char*>(header), sizeof header);
    bytes.append(64, '\0');
    const std::string message = errorOf("pc2", bytes);
    EXPECT_NE(message.find("PC2 data shorter than its header says"), std::string::npos) << message;
}

}  // namespace
}  // namespace fd
