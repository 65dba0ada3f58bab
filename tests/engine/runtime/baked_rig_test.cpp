// Baked rigs: what is loaded evaluates bit for bit like the precompute it came from, and
// damaged or inconsistent files are refused with the problem named. The file layout is
// read here independently, from docs/BAKED_RIG.md, to craft bad files.
#include <facedrive/runtime/baked_rig.h>

#include <gtest/gtest.h>
#include <zlib.h>

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <limits>

#include <facedrive/core/missing_samples.h>
#include <facedrive/io/rig_loading.h>
#include <facedrive/precompute/rig.h>
#include <facedrive/runtime/cpu_evaluator.h>
#include <facedrive/runtime/frame_params.h>
#include <facedrive/toolkit/demo_face.h>
#include "support/lab_capture.h"
#include "support/test_rigs.h"

namespace fd {
namespace {

RigFile someRigFile() {
    RigFile file;
    file.units = "mm";
    file.alpha = 0.35;
    file.stabilize = {"ForeHead_M", "NoseTop"};
    file.meshPath = "heads/face.obj";
    return file;
}

// A demo face cut along a seam (the welded path), every method's tables and a basis.
struct Baked {
    Rig rig;
    std::string bytes;
};
const Baked& bakedDemo() {
    static const Baked baked = [] {
        const toolkit::DemoFace face = toolkit::makeDemoFace(30);
        std::vector<int> copyOf;
        const Mesh cut = test::cutAlongSeam(face.mesh, copyOf);
        const BlendshapeSet basis = test::smoothBasis(cut, 6);
        Baked b{test::buildRig(cut, face.features, {}, &basis), ""};
        b.bytes = formatBakedRig(someRigFile(), b.rig.runtime, "geodesics marching; methods all");
        return b;
    }();
    return baked;
}

std::vector<float> evaluate(const RigRuntime& rig, const Eigen::MatrixX3d& target, DeformationMethod method, std::vector<float>* normals) {
    auto frame = prepareFrame(rig, target, method, 0.4);
    EXPECT_TRUE(frame.ok()) << frame.error().message;
    std::vector<float> positions(3 * static_cast<size_t>(rig.mesh.vertexCount()));
    normals->resize(positions.size());
    if (frame) evaluateOnCpu(rig.tables, *frame, positions.data(), normals->data());
    return positions;
}

TEST(BakedRig, FramesEqualThePrecomputedRigBitForBitForEveryMethodAndGap) {
    const Baked& b = bakedDemo();
    auto loaded = parseBakedRig(b.bytes, "face.fdrig");
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    const RigRuntime& from = b.rig.runtime;
    const RigRuntime& to = loaded->runtime;
    const int n = from.featureCount();
    for (int gaps : {0, 1, 5}) {
        Eigen::MatrixX3d target = from.featureRest + 0.4 * Eigen::MatrixX3d::Random(n, 3);
        for (int g = 0; g < gaps; ++g) target.row((7 * g + 3) % n).setConstant(kMissing);
        for (DeformationMethod method : kAllMethods) {
            SCOPED_TRACE(std::string(methodName(method)) + ", " + std::to_string(gaps) + " missing");
            std::vector<float> na, nb;
            const std::vector<float> a = evaluate(from, target, method, &na), b2 = evaluate(to, target, method, &nb);
            ASSERT_EQ(a.size(), b2.size());
            EXPECT_EQ(std::memcmp(a.data(), b2.data(), a.size() * sizeof(float)), 0);
            EXPECT_EQ(std::memcmp(na.data(), nb.data(), na.size() * sizeof(float)), 0);
        }
    }
}

TEST(BakedRig, KeepsTheRigFileTheMeshAndTheOptions) {
    const Baked& b = bakedDemo();
    auto loaded = parseBakedRig(b.bytes, "face.fdrig");
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    EXPECT_EQ(loaded->file.path, "face.fdrig");
    EXPECT_EQ(loaded->file.units, "mm");
    EXPECT_EQ(loaded->file.alpha, 0.35);
    EXPECT_EQ(loaded->file.stabilize, (std::vector<std::string>{"ForeHead_M", "NoseTop"}));
    EXPECT_EQ(loaded->file.meshPath, "heads/face.obj");
    EXPECT_EQ(loaded->precompute, "geodesics marching; methods all");
    const RigRuntime& rt = loaded->runtime;
    ASSERT_EQ(rt.featureCount(), b.rig.runtime.featureCount());
    for (int i = 0; i < rt.featureCount(); ++i) {
        EXPECT_EQ(rt.features[i].name, b.rig.runtime.features[i].name);
        EXPECT_EQ(rt.features[i].vertex, b.rig.runtime.features[i].vertex);
    }
    EXPECT_TRUE(checkSameMesh(rt, b.rig.runtime.mesh, "face.fdrig", "face.obj").ok());
    EXPECT_EQ(rt.featureGeodesics, b.rig.runtime.featureGeodesics);
    EXPECT_EQ(rt.tables.vertexFans.ring, b.rig.runtime.tables.vertexFans.ring);
    EXPECT_EQ(rt.tables.restX, b.rig.runtime.tables.restX);
    for (DeformationMethod m : kAllMethods) EXPECT_TRUE(rt.supports(m)) << methodName(m);
    // Written and read through a file, atomically.
    const std::string path = (std::filesystem::temp_directory_path() / ("facedrive_baked_rig_test_" + std::to_string(::getpid()) + ".fdrig")).string();
    ASSERT_TRUE(writeBakedRig(path, someRigFile(), b.rig.runtime, "x").ok());
    auto read = readBakedRig(path);
    ASSERT_TRUE(read.ok()) << read.error().message;
    EXPECT_EQ(read->runtime.tables.biharmonicWeight, b.rig.runtime.tables.biharmonicWeight);
    std::filesystem::remove(path);
}

TEST(BakedRig, WithoutOptionalTablesTheirMethodsAreRefused) {
    const Mesh mesh = test::makeCurvedPatch(12);
    RigOptions options;
    options.buildGrbf = options.buildBiharmonic = false;
    const RigRuntime built = test::buildRuntime(mesh, test::scatteredFeatures(mesh, 8), options);
    auto loaded = parseBakedRig(formatBakedRig({}, built, ""), "small.fdrig");
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    EXPECT_FALSE(loaded->runtime.supports(DeformationMethod::Grbf));
    EXPECT_FALSE(loaded->runtime.supports(DeformationMethod::Biharmonic));
    EXPECT_TRUE(loaded->runtime.supports(DeformationMethod::Hybrid));
    EXPECT_FALSE(prepareFrame(loaded->runtime, built.featureRest, DeformationMethod::Biharmonic, 0.5).ok());
    EXPECT_TRUE(prepareFrame(loaded->runtime, built.featureRest, DeformationMethod::Rbf, 0.5).ok());
}

// ---- bad files, crafted through the documented layout ----

struct SectionAt {
    size_t directory = 0;  ///< the directory entry's offset
    size_t data = 0;       ///< the data's offset
    uint64_t count = 0;
};

SectionAt locate(const std::string& bytes, const std::string& name) {
    uint32_t sections = 0;
    std::memcpy(&sections, bytes.data() + 12, 4);
    size_t data = 16 + 32 * size_t{sections};
    for (uint32_t s = 0; s < sections; ++s) {
        const size_t entry = 16 + 32 * size_t{s};
        uint32_t type = 0;
        uint64_t count = 0;
        std::memcpy(&type, bytes.data() + entry + 16, 4);
        std::memcpy(&count, bytes.data() + entry + 24, 8);
        if (std::string(bytes.data() + entry, strnlen(bytes.data() + entry, 16)) == name) return {entry, data, count};
        const size_t length = count * (type == 1 ? 1 : type == 4 ? 8 : 4);
        data += (length + 7) / 8 * 8;
    }
    ADD_FAILURE() << "no section " << name;
    return {};
}

void setCount(std::string& bytes, const std::string& name, uint64_t count) { std::memcpy(&bytes[locate(bytes, name).directory + 24], &count, 8); }

std::string withChecksum(std::string bytes) {
    const uint32_t crc = static_cast<uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uInt>(bytes.size() - 4)));
    std::memcpy(&bytes[bytes.size() - 4], &crc, 4);
    return bytes;
}

std::string smallBake() {
    const Mesh mesh = test::makeCurvedPatch(8);
    return formatBakedRig(someRigFile(), test::buildRuntime(mesh, test::scatteredFeatures(mesh, 6)), "small");
}

void expectRefused(const std::string& bytes, const std::string& problem) {
    auto loaded = parseBakedRig(bytes, "bad.fdrig");
    ASSERT_FALSE(loaded.ok()) << "accepted; expected: " << problem;
    EXPECT_EQ(loaded.error().message.rfind("bad.fdrig: ", 0), 0u) << loaded.error().message;
    EXPECT_NE(loaded.error().message.find(problem), std::string::npos) << loaded.error().message;
}

TEST(BakedRig, RefusesTruncatedFilesAtEveryStage) {
    const std::string good = smallBake();
    ASSERT_TRUE(parseBakedRig(good, "good.fdrig").ok());
    expectRefused("", "not a baked rig");
    expectRefused(good.substr(0, 12), "truncated");
    expectRefused(good.substr(0, 40), "truncated");
    for (size_t cut : {good.size() / 3, good.size() / 2, good.size() - 5, good.size() - 1}) expectRefused(good.substr(0, cut), "");
    expectRefused(good + "x", "trailing bytes");
}

TEST(BakedRig, RefusesWrongMagicVersionAndChecksum) {
    const std::string good = smallBake();
    expectRefused("{\"mesh\": \"face.obj\"}", "not a baked rig");
    std::string version = good;
    version[8] = 2;
    expectRefused(withChecksum(version), "format version 2, this facedrive reads version 1");
    std::string damaged = good;
    damaged[locate(good, "pbw.weight").data + 5] ^= 0x40;
    expectRefused(damaged, "checksum mismatch");
}

TEST(BakedRig, RefusesSectionsThatDisagree) {
    const std::string good = smallBake();
    // Two float sections trade two values: the file's size still adds up.
    std::string traded = good;
    setCount(traded, "pbw.weight", locate(good, "pbw.weight").count - 2);
    setCount(traded, "rest.positions", locate(good, "rest.positions").count + 2);
    expectRefused(withChecksum(traded), "section 'rest.positions' holds 245 values, 3 x the 81 vertices need 243");
    std::string bigger = good;
    setCount(bigger, "mesh.triangles", uint64_t{1} << 60);
    expectRefused(withChecksum(bigger), "claims");
    std::string renamed = good;
    std::memcpy(&renamed[locate(good, "rbf.matrix").directory], "rbf.matrices", 12);
    expectRefused(withChecksum(renamed), "section 'rbf.matrix' is missing");
}

TEST(BakedRig, RefusesIndicesOutOfRangeAndNonFiniteValues) {
    const std::string good = smallBake();
    std::string triangle = good;
    const int32_t outside = 81;
    std::memcpy(&triangle[locate(good, "mesh.triangles").data + 4], &outside, 4);
    expectRefused(withChecksum(triangle), "a triangle names a vertex out of range");
    std::string pbw = good;
    const int32_t noFeature = 6;
    std::memcpy(&pbw[locate(good, "pbw.feature").data], &noFeature, 4);
    expectRefused(withChecksum(pbw), "PBW table names a feature out of range");
    std::string fan = good;
    const int32_t far = 1 << 30;
    std::memcpy(&fan[locate(good, "fans.offsets").data + 8], &far, 4);
    expectRefused(withChecksum(fan), "normal fans");
    std::string nan = good;
    const float notANumber = std::numeric_limits<float>::quiet_NaN();
    std::memcpy(&nan[locate(good, "biharm.weight").data + 12], &notANumber, 4);
    expectRefused(withChecksum(nan), "biharmonic tables are not all finite");
}

TEST(BakedRig, RefusesMoreFeaturesThanTheGpuTakes) {
    const Mesh mesh = test::makeCurvedPatch(24);  // 625 vertices
    std::vector<FeaturePoint> features;
    for (int v = 0; v < kMaxGpuFeatures + 1; ++v) features.push_back({"F" + std::to_string(v), v});
    RigOptions options;
    options.buildGrbf = options.buildBiharmonic = false;
    const RigRuntime many = test::buildRuntime(mesh, features, options);
    ASSERT_EQ(many.featureCount(), kMaxGpuFeatures + 1);
    expectRefused(formatBakedRig({}, many, ""), "513 features, over the 512 the GPU evaluator takes");
}

TEST(BakedRig, AnotherMeshIsNamedByItsFirstDifference) {
    const Baked& b = bakedDemo();
    Mesh moved = b.rig.runtime.mesh;
    moved.vertices(17, 1) += 1e-9;
    auto check = checkSameMesh(b.rig.runtime, moved, "face.fdrig", "other.obj");
    ASSERT_FALSE(check.ok());
    EXPECT_EQ(check.error().message, "face.fdrig was baked for another mesh than other.obj: vertex 17 is elsewhere");
    Mesh fewer = b.rig.runtime.mesh;
    fewer.vertices.conservativeResize(fewer.vertexCount() - 1, 3);
    EXPECT_NE(checkSameMesh(b.rig.runtime, fewer, "face.fdrig", "other.obj").error().message.find("vertices against"), std::string::npos);
    Mesh flipped = b.rig.runtime.mesh;
    std::swap(flipped.triangles(4, 1), flipped.triangles(4, 2));
    EXPECT_NE(checkSameMesh(b.rig.runtime, flipped, "face.fdrig", "other.obj").error().message.find("triangle 4 joins other vertices"), std::string::npos);
}

}  // namespace
}  // namespace fd
