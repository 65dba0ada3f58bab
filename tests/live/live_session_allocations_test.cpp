// The live path's promise: a steady stream allocates nothing per frame. This binary counts
// every allocation its own code makes (support/allocation_counter.h) while the real
// per-datagram path runs: decode, order,
// markers to target features, frame solve (LiveSession: blendshape weights too), and the CPU evaluator. Its result
// is checked against the offline chain of the same capture plan frame by frame.
#include <facedrive/live/live_session.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include <facedrive/capture/capture_plan.h>
#include <facedrive/core/missing_samples.h>
#include <facedrive/precompute/rig.h>
#include <facedrive/runtime/cpu_evaluator.h>
#include <facedrive/standalone/gpu_evaluator.h>
#include <facedrive/toolkit/demo_basis.h>
#include <facedrive/toolkit/demo_face.h>
#include "support/allocation_counter.h"

namespace fd {
namespace {

struct Stream {
    toolkit::DemoFace face = toolkit::makeDemoFace(40);
    MarkerSet capture = toolkit::makeDemoCapture(face, 60);

    /// Frame k as its datagram; `lost` markers sent as NaN.
    std::vector<uint8_t> datagram(int k, const std::vector<int>& lost = {}) const {
        live::LiveFrame frame;
        frame.number = k;
        for (int m = 0; m < capture.markerCount(); ++m) {
            const bool gone = std::find(lost.begin(), lost.end(), m) != lost.end();
            const float nan = std::nanf("");
            frame.markers.push_back({capture.labels[m], gone ? nan : float(capture.positions(k, 3 * m)), gone ? nan : float(capture.positions(k, 3 * m + 1)),
                                     gone ? nan : float(capture.positions(k, 3 * m + 2))});
        }
        return live::encodeFrame(frame);
    }
};

/// The plan both chains run: stabilised on the face's list, a lost marker left out at
/// once (a new set of present features).
CapturePlanOptions planOptions(const toolkit::DemoFace& face, DeformationMethod method) {
    CapturePlanOptions o;
    o.stabilize.mode = StabilizationOptions::Mode::Labels;
    o.stabilize.labels = face.stabilize;
    o.maxGapFrames = 0;
    o.solve = {method, 0.5};
    // With the face's shapes, the markers as they are: the head's pose is then refined by
    // the shapes each frame (CaptureStream), a path that must not allocate either.
    if (method == DeformationMethod::Blendshapes) o.retarget.mode = RetargetMode::None;
    o.blendStrength = 1.0;  // live's: no cross-validation in the offline take (it would cache the lost marker's set)
    o.chooseRegularisers = false;
    // The cleaner runs every frame (and must not allocate) but changes nothing: squeezed
    // into 60 frames, the demo blinks in about three, which repair would rightly leave out
    // (each a new set of present features).
    o.clean.mode = CleaningMode::Report;
    return o;
}

class LiveSessionAllocations : public ::testing::TestWithParam<DeformationMethod> {};

TEST_P(LiveSessionAllocations, ASteadyStreamAllocatesNothingPerFrame) {
    static const Stream stream;
    static const BlendshapeSet basis = toolkit::makeDemoBasis(stream.face.mesh, 8, 0.15);
    const auto built = Rig::build(stream.face.mesh, stream.face.features, {}, &basis);  // its own: no factorisation cached by another method's run
    ASSERT_TRUE(built.ok()) << built.error().message;
    const RigRuntime& rig = built->runtime;
    RigFile rigFile;  // what the plan reads of one: the units
    auto plan = CapturePlan::create(rig, rigFile, planOptions(stream.face, GetParam()));
    ASSERT_TRUE(plan.ok()) << plan.error().message;
    auto liveCapture = plan->live();
    ASSERT_TRUE(liveCapture.ok()) << liveCapture.error().message;
    live::LiveSession session(std::move(*liveCapture), plan->solver());
    CpuEvaluator evaluator(rig.tables);
    std::vector<float> positions(3 * static_cast<size_t>(rig.mesh.vertexCount()));
    const int frames = stream.capture.frameCount(), lostFrom = 30;
    const int lostMarker = stream.capture.markerIndex(rig.features[5].name);
    std::vector<std::vector<uint8_t>> datagrams;
    for (int k = 0; k < frames; ++k) datagrams.push_back(k < lostFrom ? stream.datagram(k) : stream.datagram(k, {lostMarker}));

    // The offline chain on the same capture as sent (float32, the lost marker lost there too).
    MarkerSet offline = stream.capture;
    offline.positions = offline.positions.cast<float>().cast<double>();
    for (int k = lostFrom; k < frames; ++k) offline.positions.block<1, 3>(k, 3 * lostMarker).setConstant(kMissing);
    auto take = plan->take(offline, "offline");
    ASSERT_TRUE(take.ok()) << take.error().message;
    const FeatureFrames* expected = &take->frames;

    long counted = 0, sizing = 0, newSet = 0;
    std::vector<int> allocatingFrames;
    for (int k = 0; k < frames; ++k) {
        const long before = test::allocationsSoFar();
        const live::Outcome outcome = session.accept(datagrams[k].data(), datagrams[k].size());
        const bool evaluated = outcome == live::Outcome::Applied && evaluator.evaluate(session.params(), positions.data(), nullptr).ok();
        const long made = test::allocationsSoFar() - before;
        ASSERT_TRUE(evaluated) << "frame " << k << ": " << session.lastRejection();
        // Frames 0 and 1 size the buffers; the first frame without the marker factorises
        // its new set (and caches it): those may allocate, no other may.
        if (k > 1 && k != lostFrom) counted += made;
        if (k == 0) sizing = made;
        if (k == lostFrom) newSet = made;
        if (made > 0 && k > 1 && k != lostFrom) allocatingFrames.push_back(k);
        auto wanted = prepareFrame(rig, expected->positions[k], GetParam(), 0.5);
        ASSERT_TRUE(wanted.ok());
        for (size_t i = 0; i < wanted->displacement.size(); ++i) ASSERT_NEAR(session.params().displacement[i], wanted->displacement[i], 1e-5f) << "frame " << k;
        ASSERT_EQ(session.params().weights.size(), wanted->weights.size());
        for (size_t s = 0; s < wanted->weights.size(); ++s) ASSERT_NEAR(session.params().weights[s], wanted->weights[s], 1e-5f) << "frame " << k;
    }
    EXPECT_EQ(counted, 0) << "allocations in frames that should make none; the first: " << (allocatingFrames.empty() ? -1 : allocatingFrames[0]);
    EXPECT_GT(session.cleaning().rejectedSamples, 0);  // its path for a fault ran too
    // The counter sees this path: the first frame sizes its buffers, a new set of present
    // features its factorisation (the biharmonic completion's; hybrid's and GRBF's solves).
    EXPECT_GT(sizing, 0);
    EXPECT_GT(newSet, 0);
    EXPECT_EQ(session.counts().applied, frames);
}

INSTANTIATE_TEST_SUITE_P(Methods, LiveSessionAllocations,
                         ::testing::Values(DeformationMethod::Biharmonic, DeformationMethod::Hybrid, DeformationMethod::Grbf, DeformationMethod::Blendshapes),
                         [](const auto& info) { return std::string(methodName(info.param)); });

// `live --backend vulkan`: a frame through the GPU evaluator allocates nothing in
// facedrive's code (the driver's own allocations, in C, are not counted).
TEST(GpuEvaluatorAllocations, AFrameAllocatesNothingInFacedrive) {
    auto device = standalone::StandaloneDevice::create();
    if (!device) {
        const char* ci = std::getenv("CI");
        if (ci && std::string(ci) == "true") FAIL() << device.error().message;
        GTEST_SKIP() << device.error().message;
    }
    const toolkit::DemoFace face = toolkit::makeDemoFace(30);
    auto built = Rig::build(face.mesh, face.features);
    ASSERT_TRUE(built.ok());
    const RigRuntime& rig = built->runtime;
    auto evaluator = standalone::GpuEvaluator::create(**device, rig.tables);
    ASSERT_TRUE(evaluator.ok()) << evaluator.error().message;
    ASSERT_TRUE((*evaluator)->timeVertexWrites().ok());  // as `live` runs it
    auto frame = prepareFrame(rig, rig.featureRest, DeformationMethod::Biharmonic, 0.5);
    ASSERT_TRUE(frame.ok());
    std::vector<float> positions(3 * static_cast<size_t>(rig.mesh.vertexCount()));
    ASSERT_TRUE((*evaluator)->evaluate(*frame, positions.data(), nullptr).ok());
    const long before = test::allocationsSoFar();
    bool ok = true;
    for (int k = 0; k < 20; ++k) ok = ok && (*evaluator)->evaluate(*frame, positions.data(), nullptr).ok();
    const long made = test::allocationsSoFar() - before;
    ASSERT_TRUE(ok);
    EXPECT_EQ(made, 0) << "allocations in 20 frames";
}

// The counter sees what it should: a vector made between two readings is counted.
TEST(AllocationCounter, CountsWhatTheCodeAllocates) {
    const long before = test::allocationsSoFar();
    std::vector<double>* v = new std::vector<double>(1000, 1.0);
    Eigen::MatrixXd m = Eigen::MatrixXd::Ones(50, 50);
    const long made = test::allocationsSoFar() - before;
    EXPECT_GE(made, 3) << "the vector object, its storage, and the Eigen matrix's (through malloc)";
    delete v;
    EXPECT_EQ(m.sum(), 2500.0);
}

}  // namespace
}  // namespace fd
