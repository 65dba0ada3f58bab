// GpuBatch: many faces in one dispatch per pass, each against the CPU evaluator: every
// method, mixed meshes and feature counts, faces updated on their own, a face removed
// mid-run, and the outputs it refuses.
#include <facedrive/vulkan/gpu_batch.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <memory>
#include <vector>

#include <facedrive/runtime/rig_tables.h>
#include <facedrive/toolkit/demo_face.h>
#include "support/gpu_checks.h"
#include "support/test_rigs.h"
#include "support/vulkan_environment.h"

namespace fd {
namespace {

using test::expectMatchesCpu;
using test::expectNoValidationMessages;
using test::randomFrame;
using test::vulkanDevice;
using test::vulkanEvaluator;

#define FD_REQUIRE_BATCHES()                                                                                   \
    do {                                                                                                       \
        FD_REQUIRE_VULKAN();                                                                                   \
        if (!vulkanEvaluator().supportsBatches()) GTEST_SKIP() << "the device has no buffer device addresses"; \
    } while (0)

/// One face of the test: its rig, its place in the shared vertex buffer and its method.
struct Face {
    RigRuntime rig;
    DeformationMethod method;
    uint32_t stride, positionOffset;
    int32_t normalOffset;
    size_t firstFloat = 0;  ///< where its vertex 0 starts in the vertex buffer
    std::unique_ptr<vk::GpuRig> gpu;
    vk::OutputId output = 0;
    FrameParams frame;  ///< the parameters it was last given
};

std::vector<Face> makeFaces() {
    std::vector<Face> faces;
    const toolkit::DemoFace small = toolkit::makeDemoFace(24), medium = toolkit::makeDemoFace(30), large = toolkit::makeDemoFace(37);
    const Mesh patch15 = test::makeCurvedPatch(15), patch20 = test::makeCurvedPatch(20), patch12 = test::makeCurvedPatch(12);
    faces.push_back({test::buildRuntime(medium.mesh, medium.features), DeformationMethod::Hybrid, 6, 0, 3});
    faces.push_back({test::buildRuntime(patch15, test::scatteredFeatures(patch15, 9)), DeformationMethod::Pbw, 3, 0, -1});
    faces.push_back({test::buildRuntime(patch20, test::scatteredFeatures(patch20, 12)), DeformationMethod::Rbf, 8, 2, 5});
    faces.push_back({test::buildRuntime(small.mesh, small.features), DeformationMethod::Grbf, 6, 0, 3});
    faces.push_back({test::buildRuntime(large.mesh, large.features), DeformationMethod::Biharmonic, 6, 3, 0});
    faces.push_back({test::buildRuntime(patch12, test::scatteredFeatures(patch12, 5)), DeformationMethod::Biharmonic, 6, 0, 3});
    RigOptions inverse;
    inverse.grbfKernel = RadialKernel::InverseMultiquadric;
    faces.push_back({test::buildRuntime(patch12, test::scatteredFeatures(patch12, 7), inverse), DeformationMethod::Grbf, 3, 0, -1});
    // Blendshapes: on their residual's float and compact tables, and alone.
    const BlendshapeSet mediumShapes = test::smoothBasis(medium.mesh, 6), patchShapes = test::smoothBasis(patch15, 5);
    faces.push_back({test::buildRuntime(medium.mesh, medium.features, {}, &mediumShapes), DeformationMethod::Blendshapes, 6, 0, 3});
    faces.push_back({test::buildRuntime(medium.mesh, medium.features, {}, &mediumShapes), DeformationMethod::Blendshapes, 6, 3, 0});
    faces.push_back({test::buildRuntime(patch15, test::scatteredFeatures(patch15, 9), {}, &patchShapes), DeformationMethod::BlendshapesOnly, 6, 0, 3});
    EXPECT_TRUE(compactBiharmonicTables(faces[4].rig.tables).ok());
    EXPECT_TRUE(compactBiharmonicTables(faces[8].rig.tables).ok());
    size_t at = 1;  // one float in: vertex 0 of the first face is not 16-byte aligned
    for (Face& f : faces) {
        f.firstFloat = at;
        at += static_cast<size_t>(f.stride) * f.rig.mesh.vertexCount() + 5;  // a gap that nobody writes
    }
    return faces;
}

size_t totalFloats(const std::vector<Face>& faces) {
    const Face& last = faces.back();
    return last.firstFloat + static_cast<size_t>(last.stride) * last.rig.mesh.vertexCount() + 5;
}

void expectFaceMatchesCpu(const Face& f, const float* vertices) {
    SCOPED_TRACE(std::string(methodName(f.method)) + " face of " + std::to_string(f.rig.mesh.vertexCount()) + " vertices");
    const float* base = vertices + f.firstFloat;
    expectMatchesCpu(f.rig, f.frame, base + f.positionOffset, f.normalOffset >= 0 ? base + f.normalOffset : nullptr, f.stride, 0);
}

TEST(GpuBatch, EachFaceEqualsTheCpuEvaluatorThroughUpdatesAndRemoval) {
    FD_REQUIRE_BATCHES();
    std::vector<Face> faces = makeFaces();
    test::Renderer renderer(*vulkanDevice());
    const size_t floats = totalFloats(faces);
    float* vertices = renderer.makeVertexBuffer(4 * floats);
    std::fill(vertices, vertices + floats, -7.25f);
    auto batch = vk::GpuBatch::create(vulkanEvaluator(), {2, 16});
    ASSERT_TRUE(batch.ok()) << batch.error().message;
    for (Face& f : faces) {
        auto gpu = vk::GpuRig::create(vulkanEvaluator(), f.rig.tables, {2, 1});
        ASSERT_TRUE(gpu.ok()) << gpu.error().message;
        f.gpu = std::move(*gpu);
        vk::OutputBinding o{renderer.vertexBuffer(), 4 * floats, 4 * f.firstFloat, f.stride, f.positionOffset, f.normalOffset};
        auto output = f.gpu->registerOutput(o);
        ASSERT_TRUE(output.ok()) << output.error().message;
        f.output = *output;
        ASSERT_TRUE((*batch)->add(*f.gpu, f.output).ok());
    }
    renderer.submit([&](VkCommandBuffer cmd) {
        for (Face& f : faces) f.gpu->recordUpload(cmd);
    });
    for (Face& f : faces) f.gpu->releaseUploadBuffers();

    // Frame 0: every face; frame 1: every other face (the rest keep their poses); frame 2:
    // face 2 removed, then the rest again; frame 3: face 2 back in.
    for (uint32_t frameIndex = 0; frameIndex < 4; ++frameIndex) {
        SCOPED_TRACE("frame " + std::to_string(frameIndex));
        const uint32_t slot = frameIndex % 2;
        if (frameIndex == 2) {
            ASSERT_TRUE((*batch)->remove(*faces[2].gpu, faces[2].output));
            EXPECT_FALSE((*batch)->remove(*faces[2].gpu, faces[2].output));
            std::fill(vertices + faces[2].firstFloat, vertices + faces[3].firstFloat, -7.25f);
        }
        if (frameIndex == 3) ASSERT_TRUE((*batch)->add(*faces[2].gpu, faces[2].output).ok());
        for (size_t i = 0; i < faces.size(); ++i) {
            if (frameIndex == 1 && i % 2 == 1) continue;
            faces[i].frame =
                randomFrame(faces[i].rig, faces[i].method, 100 * frameIndex + static_cast<unsigned>(i), i == 0 ? std::vector<int>{4} : std::vector<int>{});
            ASSERT_TRUE(faces[i].gpu->update(slot, faces[i].frame).ok());
        }
        renderer.submit([&](VkCommandBuffer cmd) { (*batch)->record(cmd, slot); });
        for (size_t i = 0; i < faces.size(); ++i) {
            if (frameIndex == 2 && i == 2) {
                for (size_t k = faces[2].firstFloat; k < faces[3].firstFloat; ++k) ASSERT_EQ(vertices[k], -7.25f) << "the removed face was written";
                continue;
            }
            expectFaceMatchesCpu(faces[i], vertices);
        }
        // Nothing outside the faces' own floats was written: the gaps and what a stride skips.
        for (const Face& f : faces) {
            const size_t end = f.firstFloat + static_cast<size_t>(f.stride) * f.rig.mesh.vertexCount();
            for (size_t k = end; k < end + 5; ++k) ASSERT_EQ(vertices[k], -7.25f) << "gap float " << k;
            if (f.stride == 8)
                for (int v = 0; v < f.rig.mesh.vertexCount(); ++v) ASSERT_EQ(vertices[f.firstFloat + 8 * v], -7.25f) << "skipped float of vertex " << v;
        }
        ASSERT_EQ(vertices[0], -7.25f);
    }
    EXPECT_EQ((*batch)->faceCount(), faces.size());
    batch->reset();
    for (Face& f : faces) f.gpu.reset();
    expectNoValidationMessages();
}

// A face never given parameters is left out of the dispatch; an empty batch records nothing.
TEST(GpuBatch, FacesWithoutParametersAreLeftOut) {
    FD_REQUIRE_BATCHES();
    const Mesh patch = test::makeCurvedPatch(10);
    const RigRuntime rig = test::buildRuntime(patch, test::scatteredFeatures(patch, 6));
    test::Renderer renderer(*vulkanDevice());
    const size_t floats = 6ull * patch.vertexCount();
    float* vertices = renderer.makeVertexBuffer(4 * floats);
    std::fill(vertices, vertices + floats, -7.25f);
    auto batch = vk::GpuBatch::create(vulkanEvaluator(), {1, 4});
    auto gpu = vk::GpuRig::create(vulkanEvaluator(), rig.tables, {1, 1});
    ASSERT_TRUE(batch.ok() && gpu.ok());
    auto output = (*gpu)->registerOutput({renderer.vertexBuffer(), 4 * floats, 0, 6, 0, 3});
    ASSERT_TRUE(output.ok());
    renderer.submit([&](VkCommandBuffer cmd) {
        (*gpu)->recordUpload(cmd);
        (*batch)->record(cmd, 0);  // empty
    });
    ASSERT_TRUE((*batch)->add(**gpu, *output).ok());
    renderer.submit([&](VkCommandBuffer cmd) { (*batch)->record(cmd, 0); });
    for (size_t k = 0; k < floats; ++k) ASSERT_EQ(vertices[k], -7.25f);
    const FrameParams frame = randomFrame(rig, DeformationMethod::Hybrid, 3);
    ASSERT_TRUE((*gpu)->update(0, frame).ok());
    renderer.submit([&](VkCommandBuffer cmd) { (*batch)->record(cmd, 0); });
    expectMatchesCpu(rig, frame, vertices, vertices + 3, 6, 0);
    batch->reset();
    gpu->reset();
    expectNoValidationMessages();
}

// A crowd of one head: faces made with createSharingTables read the first face's tables
// (one upload), each with its own pose, in a batch and on their own, equal to the CPU;
// the first face destroyed before the others leaves them working.
TEST(GpuBatch, FacesSharingOneRigsTablesEachHaveTheirOwnPose) {
    FD_REQUIRE_BATCHES();
    const toolkit::DemoFace head = toolkit::makeDemoFace(24);
    const BlendshapeSet shapes = test::smoothBasis(head.mesh, 4);
    const RigRuntime rig = test::buildRuntime(head.mesh, head.features, {}, &shapes);
    constexpr int kFaces = 4;
    test::Renderer renderer(*vulkanDevice());
    const size_t perFace = 6ull * rig.mesh.vertexCount(), floats = kFaces * perFace;
    float* vertices = renderer.makeVertexBuffer(4 * floats);
    auto batch = vk::GpuBatch::create(vulkanEvaluator(), {1, 8});
    ASSERT_TRUE(batch.ok()) << batch.error().message;
    std::vector<std::unique_ptr<vk::GpuRig>> gpus;
    std::vector<vk::OutputId> outputs;
    for (int f = 0; f < kFaces; ++f) {
        auto gpu = f == 0 ? vk::GpuRig::create(vulkanEvaluator(), rig.tables, {1, 2}) : vk::GpuRig::createSharingTables(*gpus[0], {1, 2});
        ASSERT_TRUE(gpu.ok()) << gpu.error().message;
        auto output = (*gpu)->registerOutput({renderer.vertexBuffer(), 4 * floats, 4 * f * perFace, 6, 0, 3});
        ASSERT_TRUE(output.ok()) << output.error().message;
        ASSERT_TRUE((*batch)->add(**gpu, *output).ok());
        gpus.push_back(std::move(*gpu));
        outputs.push_back(*output);
    }
    renderer.submit([&](VkCommandBuffer cmd) {
        for (auto& g : gpus) g->recordUpload(cmd);  // the shared faces record nothing
    });
    for (auto& g : gpus) g->releaseUploadBuffers();
    const DeformationMethod methods[kFaces] = {DeformationMethod::Hybrid, DeformationMethod::Blendshapes, DeformationMethod::Biharmonic,
                                               DeformationMethod::Pbw};
    std::vector<FrameParams> frames;
    for (int f = 0; f < kFaces; ++f) {
        frames.push_back(randomFrame(rig, methods[f], 40 + f));
        ASSERT_TRUE(gpus[f]->update(0, frames[f]).ok());
    }
    renderer.submit([&](VkCommandBuffer cmd) { (*batch)->record(cmd, 0); });
    for (int f = 0; f < kFaces; ++f) {
        SCOPED_TRACE("face " + std::to_string(f) + " in the batch");
        expectMatchesCpu(rig, frames[f], vertices + f * perFace, vertices + f * perFace + 3, 6, 0);
    }
    // The first face gone, the others record on their own from the tables it made.
    ASSERT_TRUE((*batch)->remove(*gpus[0], outputs[0]));
    batch->reset();
    gpus[0].reset();
    std::fill(vertices, vertices + floats, -7.25f);
    renderer.submit([&](VkCommandBuffer cmd) {
        for (int f = 1; f < kFaces; ++f) gpus[f]->record(cmd, 0, outputs[f]);
    });
    for (int f = 1; f < kFaces; ++f) {
        SCOPED_TRACE("face " + std::to_string(f) + " alone, the first face destroyed");
        expectMatchesCpu(rig, frames[f], vertices + f * perFace, vertices + f * perFace + 3, 6, 0);
    }
    gpus.clear();
    expectNoValidationMessages();
}

TEST(GpuBatch, RefusesOverlapsFullBatchesAndMismatchedRigs) {
    FD_REQUIRE_BATCHES();
    const Mesh patch = test::makeCurvedPatch(8);
    const RigRuntime rig = test::buildRuntime(patch, test::scatteredFeatures(patch, 5));
    const int nv = patch.vertexCount();
    test::Renderer renderer(*vulkanDevice());
    const VkDeviceSize bytes = 3 * 12ull * nv;
    renderer.makeVertexBuffer(bytes);
    auto batch = vk::GpuBatch::create(vulkanEvaluator(), {2, 2});
    ASSERT_TRUE(batch.ok());
    std::vector<std::unique_ptr<vk::GpuRig>> rigs;
    for (int k = 0; k < 4; ++k) {
        auto made = vk::GpuRig::create(vulkanEvaluator(), rig.tables, {k == 3 ? 1u : 2u, 2});
        ASSERT_TRUE(made.ok()) << made.error().message;
        rigs.push_back(std::move(*made));
    }
    const VkBuffer buffer = renderer.vertexBuffer();
    const vk::OutputId first = *rigs[0]->registerOutput({buffer, bytes, 0, 3, 0, -1});
    ASSERT_TRUE((*batch)->add(*rigs[0], first).ok());
    auto again = (*batch)->add(*rigs[0], first);
    ASSERT_FALSE(again.ok());
    EXPECT_NE(again.error().message.find("already"), std::string::npos) << again.error().message;
    // Its last vertex's z and the next face's first x share a float.
    const vk::OutputId overlapping = *rigs[1]->registerOutput({buffer, bytes, 12ull * nv - 4, 3, 0, -1});
    auto overlap = (*batch)->add(*rigs[1], overlapping);
    ASSERT_FALSE(overlap.ok());
    EXPECT_NE(overlap.error().message.find("overlaps that of face 0"), std::string::npos) << overlap.error().message;
    const vk::OutputId adjacent = *rigs[1]->registerOutput({buffer, bytes, 12ull * nv, 3, 0, -1});
    EXPECT_TRUE((*batch)->add(*rigs[1], adjacent).ok());
    const vk::OutputId third = *rigs[2]->registerOutput({buffer, bytes, 24ull * nv, 3, 0, -1});
    auto full = (*batch)->add(*rigs[2], third);
    ASSERT_FALSE(full.ok());
    EXPECT_NE(full.error().message.find("maxFaces"), std::string::npos) << full.error().message;
    ASSERT_TRUE((*batch)->remove(*rigs[1], adjacent));
    const vk::OutputId oneSlot = *rigs[3]->registerOutput({buffer, bytes, 24ull * nv, 3, 0, -1});
    auto slots = (*batch)->add(*rigs[3], oneSlot);
    ASSERT_FALSE(slots.ok());
    EXPECT_NE(slots.error().message.find("frame slots"), std::string::npos) << slots.error().message;
    EXPECT_FALSE((*batch)->add(*rigs[2], 7).ok());  // not registered
    auto other = vk::DeviceEvaluator::create(vulkanDevice()->context());
    ASSERT_TRUE(other.ok());
    auto foreign = vk::GpuRig::create(**other, rig.tables);
    ASSERT_TRUE(foreign.ok());
    const vk::OutputId foreignOutput = *(*foreign)->registerOutput({buffer, bytes, 24ull * nv, 3, 0, -1});
    auto mismatched = (*batch)->add(**foreign, foreignOutput);
    ASSERT_FALSE(mismatched.ok());
    EXPECT_NE(mismatched.error().message.find("another DeviceEvaluator"), std::string::npos) << mismatched.error().message;
    foreign->reset();
    other->reset();
    batch->reset();
    rigs.clear();
    expectNoValidationMessages();
}

}  // namespace
}  // namespace fd
