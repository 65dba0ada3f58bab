// Morph-target compression against an animation of known rank, and the .glb read back:
// frames reconstructed from the file, its times, units and weight range.
#include <facedrive/io/gltf_export.h>

#include <unistd.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>

#include <facedrive/runtime/vertex_normals.h>
#include <facedrive/toolkit/procedural_mesh.h>

namespace fd {
namespace {

/// Frames of `mesh` moved by three fixed displacement fields with weights that vary in
/// time and in sign, the third `smallest` times the others.
std::vector<std::vector<float>> threeModeAnimation(const Mesh& mesh, int frames, double smallest) {
    std::vector<std::vector<float>> out(frames, std::vector<float>(3 * mesh.vertexCount()));
    for (int t = 0; t < frames; ++t)
        for (int v = 0; v < mesh.vertexCount(); ++v) {
            const double x = mesh.vertices(v, 0), y = mesh.vertices(v, 1);
            const double a = std::sin(0.3 * t), b = std::cos(0.17 * t) - 0.2, c = smallest * std::sin(0.05 * t + 1.0);
            const double d[3] = {a * y, b * x * y + c * x, a * x * x + c * std::cos(3 * y)};
            for (int k = 0; k < 3; ++k) out[t][3 * v + k] = static_cast<float>(mesh.vertices(v, k) + d[k]);
        }
    return out;
}

std::vector<float> restOf(const Mesh& mesh) {
    std::vector<float> rest(3 * mesh.vertexCount());
    for (int v = 0; v < mesh.vertexCount(); ++v)
        for (int k = 0; k < 3; ++k) rest[3 * v + k] = static_cast<float>(mesh.vertices(v, k));
    return rest;
}

double unexplained(const std::vector<float>& rest, const std::vector<std::vector<float>>& truth, const std::vector<std::vector<float>>& approx) {
    double err = 0, motion = 0;
    for (size_t t = 0; t < truth.size(); ++t)
        for (size_t i = 0; i < rest.size(); ++i) {
            err += std::pow(double(approx[t][i]) - truth[t][i], 2);
            motion += std::pow(double(truth[t][i]) - rest[i], 2);
        }
    return std::sqrt(err / motion);
}

TEST(MorphTargets, FindTheRankAndReportWhatTheyLeave) {
    const Mesh mesh = toolkit::makeGrid(12, 10, 2.0, 1.5);
    const auto frames = threeModeAnimation(mesh, 80, 0.02);
    const auto rest = restOf(mesh);
    auto all = compressToMorphTargets(rest, frames, {}, "anim");
    ASSERT_TRUE(all.ok()) << all.error().message;
    EXPECT_EQ(all->targets.rows(), 3);  // 0.5% needs the small third mode
    EXPECT_LT(all->unexplained, 1e-4);
    MorphTargetOptions two;
    two.targets = 2;
    auto truncated = compressToMorphTargets(rest, frames, two, "anim");
    ASSERT_TRUE(truncated.ok());
    ASSERT_EQ(truncated->targets.rows(), 2);
    std::vector<std::vector<float>> approx(frames.size(), rest);
    for (size_t t = 0; t < frames.size(); ++t)
        for (int k = 0; k < 2; ++k)
            for (size_t i = 0; i < rest.size(); ++i) approx[t][i] += truncated->coefficients(t, k) * truncated->targets(k, i);
    const double measured = unexplained(rest, frames, approx);
    EXPECT_GT(measured, 1e-3);  // the third mode is lost
    EXPECT_NEAR(truncated->unexplained, measured, 1e-3 * measured + 1e-6);
    EXPECT_NEAR((truncated->targets * truncated->targets.transpose()).cast<double>().norm(), std::sqrt(2.0), 1e-4);  // orthonormal
}

TEST(MorphTargets, RefuseWhatCannotBeCompressed) {
    const Mesh mesh = toolkit::makeGrid(3, 3, 1.0, 1.0);
    const auto rest = restOf(mesh);
    EXPECT_NE(compressToMorphTargets(rest, {}, {}, "a.pc2").error().message.find("a.pc2: no frames"), std::string::npos);
    auto wrong = compressToMorphTargets(rest, {std::vector<float>(6)}, {}, "a.pc2");
    EXPECT_NE(wrong.error().message.find("frame 0 has 2 vertices, the mesh has 16"), std::string::npos) << wrong.error().message;
    MorphTargetOptions many;
    many.targets = 3;
    EXPECT_NE(compressToMorphTargets(rest, {rest, rest}, many, "a.pc2").error().message.find("3 targets asked for 2 frames"), std::string::npos);
    auto still = compressToMorphTargets(rest, {rest, rest}, {}, "a.pc2");  // nothing moves: nothing to keep
    ASSERT_TRUE(still.ok());
    EXPECT_EQ(still->targets.rows(), 0);
    EXPECT_EQ(still->unexplained, 0.0);
}

/// The JSON and binary chunks of a .glb.
struct Glb {
    nlohmann::json json;
    std::string bin;
    template <class T>
    std::vector<T> accessor(int index) const {
        const auto& a = json["accessors"][index];
        const auto& view = json["bufferViews"][a["bufferView"].get<int>()];
        const int width = a["type"] == "VEC3" ? 3 : 1;
        std::vector<T> out(a["count"].get<size_t>() * width);
        std::memcpy(out.data(), bin.data() + view["byteOffset"].get<size_t>(), out.size() * sizeof(T));
        return out;
    }
};

Glb parseGlb(const std::string& bytes) {
    uint32_t header[5];
    std::memcpy(header, bytes.data(), sizeof header);
    EXPECT_EQ(header[0], 0x46546C67u);
    EXPECT_EQ(header[1], 2u);
    EXPECT_EQ(header[2], bytes.size());
    Glb glb;
    glb.json = nlohmann::json::parse(bytes.substr(20, header[3]));
    uint32_t binLength;
    std::memcpy(&binLength, bytes.data() + 20 + header[3], 4);
    glb.bin = bytes.substr(28 + header[3], binLength);
    return glb;
}

TEST(GltfExport, TheFilePlaysTheAnimationAtItsRateInMetres) {
    const Mesh mesh = toolkit::makeGrid(12, 10, 20.0, 15.0);  // centimetres
    const auto frames = threeModeAnimation(mesh, 50, 0.5);
    GltfExportOptions options;
    options.rateHz = 25.0;
    options.metresPerUnit = 0.01;
    GltfExportReport report;
    auto bytes = formatGlb(mesh, frames, options, "face.glb", &report);
    ASSERT_TRUE(bytes.ok()) << bytes.error().message;
    EXPECT_EQ(report.components, 3);
    EXPECT_EQ(report.bytes, bytes->size());
    const Glb glb = parseGlb(*bytes);
    const auto& primitive = glb.json["meshes"][0]["primitives"][0];
    const auto positions = glb.accessor<float>(primitive["attributes"]["POSITION"]);
    ASSERT_EQ(positions.size(), 3u * mesh.vertexCount());
    for (int v = 0; v < mesh.vertexCount(); ++v) EXPECT_FLOAT_EQ(positions[3 * v + 1], 0.01f * static_cast<float>(mesh.vertices(v, 1)));
    const auto& targets = primitive["targets"];
    ASSERT_EQ(static_cast<int>(targets.size()), report.morphTargets);
    EXPECT_EQ(glb.json["meshes"][0]["extras"]["targetNames"].size(), targets.size());
    const auto& sampler = glb.json["animations"][0]["samplers"][0];
    EXPECT_EQ(sampler["interpolation"], "LINEAR");
    const auto times = glb.accessor<float>(sampler["input"]);
    const auto weights = glb.accessor<float>(sampler["output"]);
    ASSERT_EQ(times.size(), frames.size());
    ASSERT_EQ(weights.size(), frames.size() * targets.size());
    // Rest + sum of weights x targets, back in centimetres, is each frame.
    std::vector<std::vector<float>> approx(frames.size(), positions);
    for (size_t k = 0; k < targets.size(); ++k) {
        const auto target = glb.accessor<float>(targets[k]["POSITION"]);
        for (size_t t = 0; t < frames.size(); ++t) {
            const float w = weights[t * targets.size() + k];
            ASSERT_GE(w, 0.0f);
            ASSERT_LE(w, 1.0f);
            for (size_t i = 0; i < target.size(); ++i) approx[t][i] += w * target[i];
        }
    }
    for (auto& frame : approx)
        for (float& p : frame) p /= 0.01f;
    for (size_t t = 0; t < frames.size(); ++t) EXPECT_FLOAT_EQ(times[t], static_cast<float>(t / 25.0));
    const double measured = unexplained(restOf(mesh), frames, approx);
    EXPECT_LT(measured, 1e-4);
    EXPECT_NEAR(report.unexplained, measured, 1e-4);
    // Unit rest normals, one per vertex.
    const auto normals = glb.accessor<float>(primitive["attributes"]["NORMAL"]);
    for (size_t v = 0; v < normals.size(); v += 3) EXPECT_NEAR(std::hypot(normals[v], normals[v + 1], normals[v + 2]), 1.0, 1e-6);
}

// The file's normals (rest + weighted normal targets, normalised) against each frame's own.
TEST(GltfExport, NormalTargetsLightTheMovingFaceWithItsOwnNormals) {
    const Mesh mesh = toolkit::makeGrid(12, 10, 20.0, 15.0);
    // The three modes at a tenth of their size: normals that turn by tens of degrees, not flip.
    auto frames = threeModeAnimation(mesh, 50, 0.5);
    const std::vector<float> still = restOf(mesh);
    for (auto& frame : frames)
        for (size_t i = 0; i < frame.size(); ++i) frame[i] = still[i] + 0.1f * (frame[i] - still[i]);
    GltfExportOptions options;
    options.rateHz = 25.0;
    GltfExportReport report;
    auto bytes = formatGlb(mesh, frames, options, "face.glb", &report);
    ASSERT_TRUE(bytes.ok()) << bytes.error().message;
    const Glb glb = parseGlb(*bytes);
    const auto& primitive = glb.json["meshes"][0]["primitives"][0];
    const auto& targets = primitive["targets"];
    const auto weights = glb.accessor<float>(glb.json["animations"][0]["samplers"][0]["output"]);
    const auto rest = glb.accessor<float>(primitive["attributes"]["NORMAL"]);
    const VertexFanTable fans = buildVertexFanTable(mesh.triangles, mesh.vertexCount());
    std::vector<double> angles;
    for (size_t t = 0; t < frames.size(); ++t) {
        std::vector<double> file(rest.begin(), rest.end());
        for (size_t k = 0; k < targets.size(); ++k) {
            ASSERT_TRUE(targets[k].contains("NORMAL"));
            const auto delta = glb.accessor<float>(targets[k]["NORMAL"]);
            for (size_t i = 0; i < delta.size(); ++i) file[i] += weights[t * targets.size() + k] * delta[i];
        }
        std::vector<float> truth(frames[t].size());
        computeVertexNormals(frames[t].data(), fans, mesh.vertexCount(), truth.data());
        for (size_t v = 0; v < truth.size(); v += 3) {
            const double length = std::hypot(file[v], file[v + 1], file[v + 2]);
            const double cosine = (file[v] * truth[v] + file[v + 1] * truth[v + 1] + file[v + 2] * truth[v + 2]) / length;
            angles.push_back(std::acos(std::clamp(cosine, -1.0, 1.0)) * 180.0 / 3.141592653589793);
        }
    }
    std::sort(angles.begin(), angles.end());
    const double p95 = angles[angles.size() * 95 / 100];
    EXPECT_NEAR(p95, report.normalAngleP95, 0.1);
    EXPECT_GT(report.restNormalAngleP95, 5.0);  // the animation turns the normals
    EXPECT_LT(report.normalAngleP95, report.restNormalAngleP95 / 4);
    EXPECT_TRUE(report.normalTargets);

    options.normalTargets = false;
    GltfExportReport bare;
    auto without = formatGlb(mesh, frames, options, "face.glb", &bare);
    ASSERT_TRUE(without.ok());
    const Glb bareGlb = parseGlb(*without);  // kept alive: the loop walks into it
    for (const auto& target : bareGlb.json["meshes"][0]["primitives"][0]["targets"]) EXPECT_FALSE(target.contains("NORMAL"));
    EXPECT_FALSE(bare.normalTargets);
    EXPECT_EQ(bare.normalAngleP95, bare.restNormalAngleP95);
    EXPECT_NEAR(bare.restNormalAngleP95, report.restNormalAngleP95, 1e-9);
    EXPECT_LT(without->size(), bytes->size());
    // At full size the modes fold the grid over: no linear fit follows normals that flip,
    // and the export leaves the targets out rather than light it worse.
    options.normalTargets = true;
    GltfExportReport folded;
    auto large = formatGlb(mesh, threeModeAnimation(mesh, 50, 0.5), options, "face.glb", &folded);
    ASSERT_TRUE(large.ok());
    EXPECT_FALSE(folded.normalTargets);
    const Glb foldedGlb = parseGlb(*large);
    for (const auto& target : foldedGlb.json["meshes"][0]["primitives"][0]["targets"]) EXPECT_FALSE(target.contains("NORMAL"));
}

TEST(GltfExport, BadOptionsWriteNothing) {
    const Mesh mesh = toolkit::makeGrid(3, 3, 1.0, 1.0);
    const auto frames = threeModeAnimation(mesh, 4, 0.1);
    const std::string path = (std::filesystem::temp_directory_path() / (std::to_string(::getpid()) + "_bad.glb")).string();
    GltfExportOptions options;  // rate 0
    auto noRate = writeGlb(mesh, frames, options, path);
    ASSERT_FALSE(noRate.ok());
    EXPECT_NE(noRate.error().message.find("frame rate 0"), std::string::npos) << noRate.error().message;
    options.rateHz = 30.0;
    options.morph.targets = 5;
    EXPECT_FALSE(writeGlb(mesh, frames, options, path).ok());
    EXPECT_FALSE(std::filesystem::exists(path));
    options.morph.targets = 0;
    EXPECT_FALSE(writeGlb(mesh, frames, options, "/nonexistent-folder/face.glb").ok());
}

}  // namespace
}  // namespace fd
