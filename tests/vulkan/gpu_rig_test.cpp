// The Vulkan evaluator against the CPU one, and GpuRig embedded as a renderer would.
#include <facedrive/capture/capture_to_features.h>
#include <facedrive/capture/mocap_reader.h>
#include <facedrive/core/missing_samples.h>
#include <facedrive/io/rig_loading.h>
#include <facedrive/mesh/obj_reader.h>
#include <facedrive/vulkan/gpu_rig.h>

#include <gtest/gtest.h>
#include <volk.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>

#include "shared_layout.h"

#include <facedrive/runtime/cpu_evaluator.h>
#include <facedrive/standalone/gpu_evaluator.h>
#include <facedrive/toolkit/demo_face.h>
#include "support/gpu_checks.h"
#include "support/test_rigs.h"
#include "support/vulkan_environment.h"

namespace fd {
namespace {

using test::expectNoValidationMessages;
using test::vulkanDevice;
using test::vulkanEvaluator;

using test::buildRuntime;
using test::expectMatchesCpu;
using test::randomFrame;
using test::Renderer;

class GpuMatchesCpu : public ::testing::TestWithParam<DeformationMethod> {};

/// A rig with a smooth basis too (support/test_rigs.h), so that every method runs: the
/// blendshape ones on its shapes.
RigRuntime buildRuntimeWithBasis(const Mesh& mesh, const std::vector<FeaturePoint>& features) {
    const BlendshapeSet basis = test::smoothBasis(mesh, 8);
    return buildRuntime(mesh, features, {}, &basis);
}

TEST_P(GpuMatchesCpu, OnMeshesThatAreNotMultiplesOfTheWorkgroup) {
    FD_REQUIRE_VULKAN();
    const Mesh patch = test::makeCurvedPatch(18);              // 361 vertices
    const toolkit::DemoFace face = toolkit::makeDemoFace(37);  // holes, ~1,100 vertices
    for (const auto& [mesh, features] : {std::pair{patch, test::scatteredFeatures(patch, 13)}, std::pair{face.mesh, face.features}}) {
        ASSERT_NE(mesh.vertexCount() % 64, 0);
        const RigRuntime rig = buildRuntimeWithBasis(mesh, features);
        auto gpu = standalone::GpuEvaluator::create(*vulkanDevice(), rig.tables);
        ASSERT_TRUE(gpu.ok()) << gpu.error().message;
        for (unsigned seed : {1u, 2u}) {
            const FrameParams frame = randomFrame(rig, GetParam(), seed);
            (*gpu)->fillOutput(std::numeric_limits<float>::quiet_NaN());  // unwritten vertices fail
            std::vector<float> positions(3 * mesh.vertexCount()), normals(3 * mesh.vertexCount());
            ASSERT_TRUE((*gpu)->evaluate(frame, positions.data(), normals.data()).ok());
            expectMatchesCpu(rig, frame, positions.data(), normals.data());
        }
    }
    expectNoValidationMessages();
}

// Every dispatch shape a device may choose (facedrive/vulkan/dispatch_shape.h), and odd
// ones, computes the same: sizes that do not divide the mesh, one vertex or many per lane.
TEST_P(GpuMatchesCpu, WithEveryDispatchShape) {
    FD_REQUIRE_VULKAN();
    const toolkit::DemoFace face = toolkit::makeDemoFace(37);
    const RigRuntime rig = buildRuntimeWithBasis(face.mesh, face.features);
    for (const vk::DispatchShape shape :
         {vk::DispatchShape{32, 1}, vk::DispatchShape{64, 1}, vk::DispatchShape{128, 1}, vk::DispatchShape{256, 8}, vk::DispatchShape{48, 3}}) {
        SCOPED_TRACE("workgroups of " + std::to_string(shape.workgroupSize) + " x " + std::to_string(shape.verticesPerInvocation));
        auto gpu = standalone::GpuEvaluator::create(*vulkanDevice(), rig.tables, shape);
        ASSERT_TRUE(gpu.ok()) << gpu.error().message;
        EXPECT_NE((*gpu)->description().find("workgroups of " + std::to_string(shape.workgroupSize) + " x"), std::string::npos) << (*gpu)->description();
        const FrameParams frame = randomFrame(rig, GetParam(), 3);
        (*gpu)->fillOutput(std::numeric_limits<float>::quiet_NaN());
        std::vector<float> positions(3 * face.mesh.vertexCount()), normals(3 * face.mesh.vertexCount());
        ASSERT_TRUE((*gpu)->evaluate(frame, positions.data(), normals.data()).ok());
        expectMatchesCpu(rig, frame, positions.data(), normals.data());
    }
    expectNoValidationMessages();
}

// Compact biharmonic tables on the device read what the CPU reads of them.
TEST(GpuRig, CompactBiharmonicTablesMatchCpu) {
    FD_REQUIRE_VULKAN();
    const toolkit::DemoFace face = toolkit::makeDemoFace(37);
    RigRuntime rig = buildRuntime(face.mesh, face.features);
    ASSERT_TRUE(compactBiharmonicTables(rig.tables).ok());
    auto gpu = standalone::GpuEvaluator::create(*vulkanDevice(), rig.tables);
    ASSERT_TRUE(gpu.ok()) << gpu.error().message;
    const FrameParams frame = randomFrame(rig, DeformationMethod::Biharmonic, 8, {3, 17});
    std::vector<float> positions(3 * face.mesh.vertexCount()), normals(3 * face.mesh.vertexCount());
    ASSERT_TRUE((*gpu)->evaluate(frame, positions.data(), normals.data()).ok());
    expectMatchesCpu(rig, frame, positions.data(), normals.data());
    expectNoValidationMessages();
}

TEST(DispatchShape, FollowsTheDeviceTypeAndSubgroupSize) {
    const auto shape = [](VkPhysicalDeviceType type, uint32_t subgroup, uint32_t limit) {
        const vk::DispatchShape s = vk::chooseDispatchShape(type, subgroup, limit);
        return std::pair{s.workgroupSize, s.verticesPerInvocation};
    };
    EXPECT_EQ(shape(VK_PHYSICAL_DEVICE_TYPE_CPU, 8, 1024), std::pair(64u, 8u));              // lavapipe, 256-bit lanes
    EXPECT_EQ(shape(VK_PHYSICAL_DEVICE_TYPE_CPU, 128, 1024), std::pair(128u, 8u));           // a subgroup larger than 64
    EXPECT_EQ(shape(VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, 32, 1024), std::pair(64u, 1u));    // NVIDIA
    EXPECT_EQ(shape(VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, 64, 1024), std::pair(128u, 1u));   // AMD wave64
    EXPECT_EQ(shape(VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU, 16, 1024), std::pair(64u, 1u));  // narrow subgroups: at least 64
    EXPECT_EQ(shape(VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, 256, 1024), std::pair(256u, 1u));  // at most 256
    EXPECT_EQ(shape(VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, 0, 1024), std::pair(64u, 1u));     // unknown: as 32
    EXPECT_EQ(shape(VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, 64, 96), std::pair(64u, 1u));      // the device's limit, whole subgroups
    EXPECT_EQ(shape(VK_PHYSICAL_DEVICE_TYPE_OTHER, 32, 48), std::pair(32u, 1u));
}

INSTANTIATE_TEST_SUITE_P(Methods, GpuMatchesCpu, ::testing::ValuesIn(kAllMethods),
                         [](const auto& info) {  // test names take letters, digits and underscores
                             std::string name = methodName(info.param);
                             std::replace(name.begin(), name.end(), '-', '_');
                             return name;
                         });

// A head as scenes hold it: 30 cm tall, in centimetres, standing 1.6 m above the origin,
// with a capture's range of motion (features moved by up to 2 cm).
TEST_P(GpuMatchesCpu, OnAHeadInCentimetresAwayFromTheOrigin) {
    FD_REQUIRE_VULKAN();
    toolkit::DemoFace face = toolkit::makeDemoFace(40);
    const Eigen::RowVector3d lo = face.mesh.vertices.colwise().minCoeff(), hi = face.mesh.vertices.colwise().maxCoeff();
    const double scale = 30.0 / (hi.y() - lo.y());
    face.mesh.vertices = ((face.mesh.vertices.rowwise() - lo) * scale).rowwise() + Eigen::RowVector3d(-10.0, 160.0, 5.0);
    const RigRuntime rig = buildRuntimeWithBasis(face.mesh, face.features);
    auto gpu = standalone::GpuEvaluator::create(*vulkanDevice(), rig.tables);
    ASSERT_TRUE(gpu.ok()) << gpu.error().message;
    std::srand(11);
    const Eigen::MatrixX3d positions = rig.featureRest + 2.0 * Eigen::MatrixX3d::Random(rig.featureCount(), 3);
    auto frame = prepareFrame(rig, positions, GetParam(), 0.5);
    ASSERT_TRUE(frame.ok());
    std::vector<float> out(3 * face.mesh.vertexCount()), normals(3 * face.mesh.vertexCount());
    ASSERT_TRUE((*gpu)->evaluate(*frame, out.data(), normals.data()).ok());
    expectMatchesCpu(rig, *frame, out.data(), normals.data());
    expectNoValidationMessages();
}

// An 11,000-vertex head, 25 cm tall and in centimetres, 1.5 m up, with 68 features moved
// by up to 1 cm: the multiquadric's terms are far larger than their sum here, so the two
// evaluators agree only where they round alike (the shaders' `precise` sums in the CPU's
// order, the CPU without contraction).
TEST_P(GpuMatchesCpu, OnAnElevenThousandVertexHeadWithSixtyEightFeatures) {
    FD_REQUIRE_VULKAN();
    static const RigRuntime rig = [] {
        toolkit::DemoFace face = toolkit::makeDemoFaceOfSize(11000);
        const Eigen::RowVector3d lo = face.mesh.vertices.colwise().minCoeff(), hi = face.mesh.vertices.colwise().maxCoeff();
        face.mesh.vertices = ((face.mesh.vertices.rowwise() - lo) * (25.0 / (hi.y() - lo.y()))).rowwise() + Eigen::RowVector3d(-10.0, 150.0, 3.0);
        return buildRuntimeWithBasis(face.mesh, toolkit::spreadFeatures(face.mesh, 68));
    }();
    auto gpu = standalone::GpuEvaluator::create(*vulkanDevice(), rig.tables);
    ASSERT_TRUE(gpu.ok()) << gpu.error().message;
    std::vector<float> out(3 * rig.mesh.vertexCount()), normals(out.size());
    for (unsigned seed : {1u, 2u, 3u}) {
        std::srand(seed);
        auto frame = prepareFrame(rig, rig.featureRest + Eigen::MatrixX3d::Random(rig.featureCount(), 3), GetParam(), 0.5);
        ASSERT_TRUE(frame.ok()) << frame.error().message;
        ASSERT_TRUE((*gpu)->evaluate(*frame, out.data(), normals.data()).ok());
        expectMatchesCpu(rig, *frame, out.data(), normals.data());
        if (vulkanDevice()->isCpu()) {  // a CPU driver's sqrt and division are IEEE's: the very same floats
            std::vector<float> cpu(out.size());
            evaluateOnCpu(rig.tables, *frame, cpu.data());
            EXPECT_EQ(std::memcmp(cpu.data(), out.data(), 4 * out.size()), 0) << "positions differ from the CPU's on " << vulkanDevice()->deviceName();
        }
    }
    expectNoValidationMessages();
}

// The real heads of ../shared/data, in centimetres (skipped where that folder is absent:
// a user's clone does not have it). Face Cap with its own performance, frames across it.
const std::string kSharedData = FACEDRIVE_SHARED_DATA;

TEST_P(GpuMatchesCpu, OnTheFaceCapPerformance) {
    FD_REQUIRE_VULKAN();
    const std::string dir = kSharedData + "/facecap_dev/";
    if (!std::filesystem::exists(dir + "rig.json")) GTEST_SKIP() << "no " << dir << " (shared data is not in a user's clone)";
    auto file = readRigFile(dir + "rig.json");
    ASSERT_TRUE(file.ok()) << file.error().message;
    file->blendshapesPath = kSharedData + "/facecap_arkit/facecap.glb";  // its own ARKit shapes, found on face.obj by position
    if (usesBlendshapes(GetParam()) && !std::filesystem::exists(file->blendshapesPath)) GTEST_SKIP() << "no " << file->blendshapesPath;
    if (!usesBlendshapes(GetParam())) file->blendshapesPath.clear();
    auto built = buildRigFromFile(*file, {});
    ASSERT_TRUE(built.ok()) << built.error().message;
    const RigRuntime* rig = &built->runtime;
    auto capture = readMocap(dir + "markers.csv");
    ASSERT_TRUE(capture.ok()) << capture.error().message;
    auto match = matchMarkersToFeatures(*rig, *capture, "markers.csv");
    ASSERT_TRUE(match.ok()) << match.error().message;
    auto gpu = standalone::GpuEvaluator::create(*vulkanDevice(), rig->tables);
    ASSERT_TRUE(gpu.ok()) << gpu.error().message;
    std::vector<float> out(3 * rig->mesh.vertexCount()), normals(out.size());
    for (int k = 0; k < capture->frameCount(); k += 67) {
        Eigen::MatrixX3d positions(rig->featureCount(), 3);
        for (int i = 0; i < rig->featureCount(); ++i) positions.row(i) = capture->positions.block<1, 3>(k, 3 * (*match)[i]);
        auto frame = prepareFrame(*rig, positions, GetParam(), 0.5);
        ASSERT_TRUE(frame.ok()) << frame.error().message;
        ASSERT_TRUE((*gpu)->evaluate(*frame, out.data(), normals.data()).ok());
        expectMatchesCpu(*rig, *frame, out.data(), normals.data());
    }
    expectNoValidationMessages();
}

// LeePerrySmith (seams welded) scaled to a 30 cm bust, 41 features moved by up to 1 cm.
TEST_P(GpuMatchesCpu, OnLeePerrySmithInCentimetres) {
    FD_REQUIRE_VULKAN();
    const std::string path = kSharedData + "/leeperrysmith/LeePerrySmith.obj";
    if (!std::filesystem::exists(path)) GTEST_SKIP() << "no " << path << " (shared data is not in a user's clone)";
    auto mesh = loadMesh(path);
    ASSERT_TRUE(mesh.ok()) << mesh.error().message;
    const Eigen::RowVector3d lo = mesh->vertices.colwise().minCoeff(), hi = mesh->vertices.colwise().maxCoeff();
    mesh->vertices *= 30.0 / (hi.y() - lo.y());
    std::vector<FeaturePoint> features;  // 41 of the scattered vertices, one per seam point
    for (const FeaturePoint& f : test::scatteredFeatures(*mesh, 60)) {
        bool seen = false;
        for (const FeaturePoint& g : features) seen |= mesh->vertices.row(f.vertex) == mesh->vertices.row(g.vertex);
        if (!seen && features.size() < 41) features.push_back(f);
    }
    const RigRuntime rig = buildRuntimeWithBasis(*mesh, features);
    auto gpu = standalone::GpuEvaluator::create(*vulkanDevice(), rig.tables);
    ASSERT_TRUE(gpu.ok()) << gpu.error().message;
    std::srand(12);
    const Eigen::MatrixX3d positions = rig.featureRest + Eigen::MatrixX3d::Random(rig.featureCount(), 3);
    auto frame = prepareFrame(rig, positions, GetParam(), 0.5);
    ASSERT_TRUE(frame.ok());
    std::vector<float> out(3 * mesh->vertexCount()), normals(out.size());
    ASSERT_TRUE((*gpu)->evaluate(*frame, out.data(), normals.data()).ok());
    expectMatchesCpu(rig, *frame, out.data(), normals.data());
    expectNoValidationMessages();
}

// The method and the GRBF kernel are specialisation constants: each pipeline on its own.
TEST(GpuRig, InverseMultiquadricGrbfMatchesCpu) {
    FD_REQUIRE_VULKAN();
    const Mesh mesh = test::makeCurvedPatch(18);
    RigOptions options;
    options.grbfKernel = RadialKernel::InverseMultiquadric;
    options.buildBiharmonic = false;
    const RigRuntime rig = buildRuntime(mesh, test::scatteredFeatures(mesh, 11), options);
    auto gpu = standalone::GpuEvaluator::create(*vulkanDevice(), rig.tables);
    ASSERT_TRUE(gpu.ok()) << gpu.error().message;
    const FrameParams frame = randomFrame(rig, DeformationMethod::Grbf, 5);
    std::vector<float> positions(3 * mesh.vertexCount()), normals(3 * mesh.vertexCount());
    ASSERT_TRUE((*gpu)->evaluate(frame, positions.data(), normals.data()).ok());
    expectMatchesCpu(rig, frame, positions.data(), normals.data());
    expectNoValidationMessages();
}

// A rig built without the GRBF or biharmonic tables has no pipeline for those methods.
TEST(GpuRig, RefusesAMethodWhoseTableWasNotBuilt) {
    FD_REQUIRE_VULKAN();
    const Mesh mesh = test::makeCurvedPatch(12);
    RigOptions options;
    options.buildGrbf = false;
    options.buildBiharmonic = false;
    const RigRuntime rig = buildRuntime(mesh, test::scatteredFeatures(mesh, 8), options);
    auto gpu = standalone::GpuEvaluator::create(*vulkanDevice(), rig.tables);
    ASSERT_TRUE(gpu.ok()) << gpu.error().message;
    std::vector<float> positions(3 * mesh.vertexCount());
    for (DeformationMethod method : {DeformationMethod::Grbf, DeformationMethod::Biharmonic}) {
        FrameParams frame = randomFrame(rig, DeformationMethod::Hybrid, 6);
        frame.method = method;
        auto result = (*gpu)->evaluate(frame, positions.data(), nullptr);
        ASSERT_FALSE(result.ok());
        EXPECT_NE(result.error().message.find(std::string("no ") + methodName(method) + " table"), std::string::npos) << result.error().message;
    }
    const FrameParams hybrid = randomFrame(rig, DeformationMethod::Hybrid, 7);
    ASSERT_TRUE((*gpu)->evaluate(hybrid, positions.data(), nullptr).ok());
    expectMatchesCpu(rig, hybrid, positions.data(), nullptr);
    expectNoValidationMessages();
}

TEST(GpuRig, NormalsOfAGivenPoseMatchCpu) {
    FD_REQUIRE_VULKAN();
    const Mesh mesh = test::makeCurvedPatch(20);
    const RigRuntime rig = buildRuntime(mesh, test::scatteredFeatures(mesh, 12));
    auto gpu = standalone::GpuEvaluator::create(*vulkanDevice(), rig.tables);
    ASSERT_TRUE(gpu.ok()) << gpu.error().message;
    // A pose from the CPU evaluator, as a point cache would hold it.
    std::vector<float> positions(3 * mesh.vertexCount()), gpuNormals(positions.size()), cpuNormals(positions.size());
    evaluateOnCpu(rig.tables, randomFrame(rig, DeformationMethod::Pbw, 9), positions.data());
    (*gpu)->fillOutput(std::numeric_limits<float>::quiet_NaN());
    ASSERT_TRUE((*gpu)->normalsOf(positions.data(), gpuNormals.data()).ok());
    computeVertexNormals(positions.data(), rig.tables.vertexFans, mesh.vertexCount(), cpuNormals.data());
    for (size_t k = 0; k < positions.size(); ++k) ASSERT_NEAR(gpuNormals[k], cpuNormals[k], 1e-5) << "float " << k;
    expectNoValidationMessages();
}

TEST(GpuRig, MissingFeaturesMatchCpu) {
    FD_REQUIRE_VULKAN();
    const Mesh mesh = test::makeCurvedPatch(20);
    const RigRuntime rig = buildRuntime(mesh, test::scatteredFeatures(mesh, 12));
    auto gpu = standalone::GpuEvaluator::create(*vulkanDevice(), rig.tables);
    ASSERT_TRUE(gpu.ok());
    const FrameParams frame = randomFrame(rig, DeformationMethod::Hybrid, 4, {2, 9});
    std::vector<float> positions(3 * mesh.vertexCount()), normals(3 * mesh.vertexCount());
    ASSERT_TRUE((*gpu)->evaluate(frame, positions.data(), normals.data()).ok());
    expectMatchesCpu(rig, frame, positions.data(), normals.data());
    expectNoValidationMessages();
}

TEST(GpuRigEmbedding, WritesPositionAndNormalIntoTheCallersInterleavedBuffer) {
    FD_REQUIRE_VULKAN();
    const toolkit::DemoFace face = toolkit::makeDemoFace(30);
    const RigRuntime rig = buildRuntime(face.mesh, face.features);
    const int nv = rig.mesh.vertexCount();
    Renderer renderer(*vulkanDevice());
    // 8 floats per vertex: uv (2), position (3), normal (3); the mesh starts 20 bytes in.
    const VkDeviceSize offset = 20;
    float* vertices = renderer.makeVertexBuffer(offset + 32ull * nv);
    const size_t first = offset / 4, total = first + 8 * nv;
    for (size_t i = 0; i < total; ++i) vertices[i] = -7.25f;  // everything not ours must stay so

    auto gpu = vk::GpuRig::create(vulkanEvaluator(), rig.tables, {2, 1});
    ASSERT_TRUE(gpu.ok()) << gpu.error().message;
    vk::OutputBinding binding;
    binding.buffer = renderer.vertexBuffer();
    binding.bufferSize = offset + 32ull * nv;  // exactly what the vertices take
    binding.offsetBytes = offset;
    binding.strideFloats = 8;
    binding.positionOffsetFloats = 2;
    binding.normalOffsetFloats = 5;
    auto output = (*gpu)->registerOutput(binding);
    ASSERT_TRUE(output.ok()) << output.error().message;
    renderer.submit([&](VkCommandBuffer cmd) { (*gpu)->recordUpload(cmd); });
    (*gpu)->releaseUploadBuffers();

    for (uint32_t frameIndex = 0; frameIndex < 3; ++frameIndex) {
        const uint32_t slot = frameIndex % 2;
        const FrameParams frame = randomFrame(rig, DeformationMethod::Hybrid, 10 + frameIndex);
        ASSERT_TRUE((*gpu)->update(slot, frame).ok());
        renderer.submit([&](VkCommandBuffer cmd) { (*gpu)->record(cmd, slot, *output); });
        expectMatchesCpu(rig, frame, vertices + first + 2, vertices + first, 8, 5);
        for (int v = 0; v < nv; ++v) {
            ASSERT_EQ(vertices[first + 8 * v], -7.25f) << "uv of vertex " << v << " was written";
            ASSERT_EQ(vertices[first + 8 * v + 1], -7.25f) << "uv of vertex " << v << " was written";
        }
        for (size_t i = 0; i < first; ++i) ASSERT_EQ(vertices[i], -7.25f) << "float " << i << " before the mesh was written";
    }
    gpu->reset();
    expectNoValidationMessages();
}

TEST(GpuRigEmbedding, TwoRigsInOneCommandBuffer) {
    FD_REQUIRE_VULKAN();
    const toolkit::DemoFace face = toolkit::makeDemoFace(24);
    const Mesh patch = test::makeCurvedPatch(15);
    const RigRuntime a = buildRuntime(face.mesh, face.features), b = buildRuntime(patch, test::scatteredFeatures(patch, 9));
    Renderer renderer(*vulkanDevice());
    const int na = a.mesh.vertexCount(), nb = b.mesh.vertexCount();
    float* vertices = renderer.makeVertexBuffer(24ull * (na + nb));
    auto ga = vk::GpuRig::create(vulkanEvaluator(), a.tables), gb = vk::GpuRig::create(vulkanEvaluator(), b.tables);
    ASSERT_TRUE(ga.ok() && gb.ok());
    const VkDeviceSize size = 24ull * (na + nb);
    vk::OutputBinding oa{renderer.vertexBuffer(), size, 0, 6, 0, 3}, ob{renderer.vertexBuffer(), size, 24ull * na, 6, 0, 3};
    auto ia = (*ga)->registerOutput(oa), ib = (*gb)->registerOutput(ob);
    ASSERT_TRUE(ia.ok() && ib.ok());
    renderer.submit([&](VkCommandBuffer cmd) {
        (*ga)->recordUpload(cmd);
        (*gb)->recordUpload(cmd);
    });
    const FrameParams fa = randomFrame(a, DeformationMethod::Pbw, 21), fb = randomFrame(b, DeformationMethod::Rbf, 22);
    ASSERT_TRUE((*ga)->update(0, fa).ok());
    ASSERT_TRUE((*gb)->update(0, fb).ok());
    renderer.submit([&](VkCommandBuffer cmd) {
        (*ga)->record(cmd, 0, *ia);
        (*gb)->record(cmd, 0, *ib);
    });
    expectMatchesCpu(a, fa, vertices, vertices, 6, 3);
    expectMatchesCpu(b, fb, vertices + 6 * na, vertices + 6 * na, 6, 3);
    ga->reset();
    gb->reset();
    expectNoValidationMessages();
}

TEST(GpuRig, RejectsBadOutputsAndFrames) {
    FD_REQUIRE_VULKAN();
    const Mesh mesh = test::makeCurvedPatch(8);
    const RigRuntime rig = buildRuntime(mesh, test::scatteredFeatures(mesh, 5));
    auto gpu = vk::GpuRig::create(vulkanEvaluator(), rig.tables, {1, 1});
    ASSERT_TRUE(gpu.ok());
    vk::OutputBinding unaligned;
    unaligned.buffer = reinterpret_cast<VkBuffer>(1);  // never used: rejected before any Vulkan call
    unaligned.offsetBytes = 2;
    EXPECT_FALSE((*gpu)->registerOutput(unaligned).ok());
    vk::OutputBinding tooNarrow = unaligned;
    tooNarrow.offsetBytes = 0;
    tooNarrow.strideFloats = 4;
    tooNarrow.normalOffsetFloats = 2;
    EXPECT_FALSE((*gpu)->registerOutput(tooNarrow).ok());
    vk::OutputBinding tooSmall = unaligned;  // the last vertex's last float is one past the buffer
    tooSmall.offsetBytes = 4;
    tooSmall.bufferSize = 4 + 12ull * mesh.vertexCount() - 4;
    auto refused = (*gpu)->registerOutput(tooSmall);
    ASSERT_FALSE(refused.ok());
    EXPECT_NE(refused.error().message.find("past its buffer"), std::string::npos) << refused.error().message;
    FrameParams wrong;
    EXPECT_FALSE((*gpu)->update(0, wrong).ok());
    EXPECT_FALSE((*gpu)->update(5, randomFrame(rig, DeformationMethod::Rbf, 1)).ok());
    gpu->reset();
    expectNoValidationMessages();
}

/// Host allocation callbacks that count live allocations and can fail the k-th one.
struct CountingAllocator {
    long live = 0, calls = 0, failAt = -1;
    static void* allocate(void* self, size_t size, size_t alignment, VkSystemAllocationScope) {
        auto* a = static_cast<CountingAllocator*>(self);
        if (a->calls++ == a->failAt) return nullptr;
        void* p = std::aligned_alloc(alignment, (size + alignment - 1) / alignment * alignment);
        if (p) ++a->live;
        return p;
    }
    static void* reallocate(void* self, void* old, size_t size, size_t alignment, VkSystemAllocationScope scope) {
        if (!old) return allocate(self, size, alignment, scope);
        if (size == 0) return free(self, old), nullptr;
        auto* a = static_cast<CountingAllocator*>(self);
        if (a->calls++ == a->failAt) return nullptr;
        void* p = std::realloc(old, size);  // alignment of realloc is malloc's, enough for Vulkan host objects here
        return p;
    }
    static void free(void* self, void* p) {
        if (!p) return;
        --static_cast<CountingAllocator*>(self)->live;
        std::free(p);
    }
    VkAllocationCallbacks callbacks() { return {this, allocate, reallocate, free, nullptr, nullptr}; }
};

TEST(GpuRig, FailedCreateLeavesNothingAllocated) {
    FD_REQUIRE_VULKAN();
    const Mesh mesh = test::makeCurvedPatch(10);
    const RigRuntime rig = buildRuntime(mesh, test::scatteredFeatures(mesh, 6));
    CountingAllocator counter;
    const VkAllocationCallbacks callbacks = counter.callbacks();
    vk::DeviceContext ctx = vulkanDevice()->context();
    ctx.allocator = &callbacks;
    // Fail the first, second, ... host allocation until create gets through.
    int failures = 0;
    for (long k = 0; k < 200; ++k) {
        counter.calls = 0;
        counter.failAt = k;
        auto evaluator = vk::DeviceEvaluator::create(ctx);
        auto gpu = evaluator.ok() ? vk::GpuRig::create(**evaluator, rig.tables) : Result<std::unique_ptr<vk::GpuRig>>(evaluator.error());
        if (gpu.ok()) {
            gpu->reset();
            evaluator->reset();
            break;
        }
        ++failures;
        EXPECT_EQ(gpu.error().code, ErrorCode::Device);
        if (evaluator.ok()) evaluator->reset();
        EXPECT_EQ(counter.live, 0) << "allocation " << k << " failed and " << counter.live << " allocations stayed alive";
    }
    EXPECT_GT(failures, 3);  // create really passed through allocation failures
    EXPECT_EQ(counter.live, 0);
    vulkanDevice()->clearValidationMessages();  // the layer reports the injected out-of-memory results
}

TEST(GpuRig, TooManyFeaturesIsAnError) {
    FD_REQUIRE_VULKAN();
    RigTables tables;
    tables.featureCount = FD_MAX_FEATURES + 1;
    auto gpu = vk::GpuRig::create(vulkanEvaluator(), tables);
    ASSERT_FALSE(gpu.ok());
    EXPECT_NE(gpu.error().message.find("at most 512"), std::string::npos) << gpu.error().message;
    expectNoValidationMessages();
}

}  // namespace
}  // namespace fd
