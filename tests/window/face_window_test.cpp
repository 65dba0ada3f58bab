// The live window on a real display (Xvfb in CI: ctest runs this binary under xvfb-run)
// and the real device (lavapipe), validation layer on: what the swapchain presents is the
// offline preview renderer's picture of the CPU evaluator's pose, frame after frame.
#include <facedrive/window/face_window.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include <facedrive/runtime/cpu_evaluator.h>
#include <facedrive/runtime/vertex_normals.h>
#include "support/allocation_counter.h"
#include "support/gpu_checks.h"
#include "support/test_rigs.h"

namespace fd {
namespace {

const Eigen::Vector3f kBackground(0.1f, 0.12f, 0.15f);

bool inCi() {
    const char* ci = std::getenv("CI");
    return ci && std::string(ci) == "true";
}

/// Skips (locally) or fails (CI=true: ctest runs this binary under xvfb-run) without a display.
#define FD_REQUIRE_DISPLAY()                                                                     \
    do {                                                                                         \
        if (std::getenv("DISPLAY")) break;                                                       \
        if (inCi()) FAIL() << "no DISPLAY: CI runs this test under xvfb-run (apt package xvfb)"; \
        GTEST_SKIP() << "no display (run under xvfb-run)";                                       \
    } while (0)

/// Pixels whose colour differs from the other picture's by more than 3 levels.
size_t differingPixels(const preview::RgbaImage& a, const preview::RgbaImage& b) {
    size_t n = 0;
    for (size_t p = 0; p < a.pixels.size(); p += 4)
        for (int c = 0; c < 3; ++c)
            if (std::abs(int(a.pixels[p + c]) - int(b.pixels[p + c])) > 3) {
                ++n;
                break;
            }
    return n;
}

size_t coveredPixels(const preview::RgbaImage& image) {
    size_t n = 0;
    for (size_t p = 0; p < image.pixels.size(); p += 4) n += std::abs(int(image.pixels[p]) - int(std::lround(255 * kBackground.x()))) > 3;
    return n;
}

TEST(FaceWindow, WhatItPresentsIsTheOfflinePictureOfTheCpuPose) {
    FD_REQUIRE_DISPLAY();
    const Mesh mesh = test::makeCurvedPatch(40);
    const RigRuntime rig = test::buildRuntime(mesh, test::scatteredFeatures(mesh, 16));
    const int width = 200, height = 150;  // not square: rows and columns cannot be swapped unseen
    const preview::PreviewCamera camera = preview::lookAt({0.3f, -0.4f, 3.2f}, {0, 0, 0}, 0.9f, float(width) / height, 0.1f, 20.0f);
    const std::vector<float> colors(3 * static_cast<size_t>(mesh.vertexCount()), 0.8f);
    int reported = 0;
    window::FaceWindowOptions options;
    options.width = width, options.height = height;
    options.validation = true;
    options.readBack = true;
    options.onVerticesWritten = [&](double ms) {
        ++reported;
        EXPECT_GT(ms, 0.0);
    };
    auto window = window::FaceWindow::create(rig.tables, mesh.triangles, colors, camera, kBackground, options);
    ASSERT_TRUE(window.ok()) << window.error().message;

    auto device = standalone::StandaloneDevice::create();  // the offline renderer's own
    ASSERT_TRUE(device.ok()) << device.error().message;
    auto renderer = preview::PreviewRenderer::create(**device, width, height, mesh.triangles, mesh.vertexCount());
    ASSERT_TRUE(renderer.ok()) << renderer.error().message;
    const int nv = mesh.vertexCount();
    std::vector<float> positions(3 * nv), normals(3 * nv);
    const int frames = 6;
    for (int k = 0; k < frames; ++k) {
        const FrameParams pose = test::randomFrame(rig, k % 2 ? DeformationMethod::Hybrid : DeformationMethod::Biharmonic, 40 + k);
        if (k % 2 == 0) {  // every other frame is read back; the others just go on screen, two in flight
            ASSERT_TRUE((*window)->draw(pose, window::LatencyClock::now()).ok());
            continue;
        }
        auto shown = (*window)->drawAndReadBack(pose, window::LatencyClock::now());
        ASSERT_TRUE(shown.ok()) << shown.error().message;
        ASSERT_EQ(shown->width, width);
        ASSERT_EQ(shown->height, height);
        evaluateOnCpu(rig.tables, pose, positions.data());
        computeVertexNormals(positions.data(), rig.tables.vertexFans, nv, normals.data());
        auto offline = (*renderer)->render(positions.data(), normals.data(), colors.data(), camera, kBackground);
        ASSERT_TRUE(offline.ok()) << offline.error().message;
        EXPECT_GT(coveredPixels(*offline), size_t(width * height / 4)) << "the patch should fill much of the frame";
        // GPU and CPU positions differ by rounding: a few edge pixels may flip.
        EXPECT_LE(differingPixels(*shown, *offline), size_t(width * height / 500)) << "frame " << k;
        // ...while the rest pose shows as a different picture: the comparison can fail.
        if (k == 1) {
            auto rest = (*renderer)->render(rig.tables.restPositions.data(), normals.data(), colors.data(), camera, kBackground);
            ASSERT_TRUE(rest.ok());
            EXPECT_GT(differingPixels(*shown, *rest), size_t(width * height / 100));
        }
    }
    ASSERT_TRUE((*window)->finish().ok());
    EXPECT_EQ(reported, frames) << "every drawn frame reports its latency";
    EXPECT_FALSE((*window)->pollClosed());
    const auto messages = (*window)->validationMessages();
    EXPECT_TRUE(messages.empty()) << messages.size() << " validation messages, the first: " << (messages.empty() ? "" : messages.front());
    EXPECT_TRUE((*device)->validationMessages().empty());
}

// A frame on screen allocates nothing in facedrive's code (the rig's update and record,
// the window's draw): counted without the validation layer, whose C++ would be counted
// too. The driver's and the window system's own allocations (C, in their libraries) are
// not counted: see docs/BENCHMARKS.md for the whole process.
TEST(FaceWindow, DrawingAFrameAllocatesNothingInFacedrive) {
    FD_REQUIRE_DISPLAY();
    const Mesh mesh = test::makeCurvedPatch(20);
    const RigRuntime rig = test::buildRuntime(mesh, test::scatteredFeatures(mesh, 12));
    long reported = 0;
    window::FaceWindowOptions options;
    options.width = options.height = 64;
    options.onVerticesWritten = [&](double) { ++reported; };
    auto window = window::FaceWindow::create(rig.tables, mesh.triangles, std::vector<float>(3 * static_cast<size_t>(mesh.vertexCount()), 0.8f),
                                             preview::lookAt({0, 0, 3}, {0, 0, 0}, 0.9f, 1.0f, 0.1f, 20.0f), kBackground, options);
    ASSERT_TRUE(window.ok()) << window.error().message;
    const FrameParams a = test::randomFrame(rig, DeformationMethod::Hybrid, 7), b = test::randomFrame(rig, DeformationMethod::Hybrid, 8);
    for (int k = 0; k < 3; ++k) ASSERT_TRUE((*window)->draw(k % 2 ? a : b, window::LatencyClock::now()).ok());  // the first frames settle
    const long before = test::allocationsSoFar();
    bool drawn = true;
    for (int k = 0; k < 20; ++k) drawn = drawn && (*window)->draw(k % 2 ? a : b, window::LatencyClock::now()).ok() && !(*window)->pollClosed();
    const long made = test::allocationsSoFar() - before;
    ASSERT_TRUE(drawn);
    EXPECT_EQ(made, 0) << "allocations in 20 frames";
    ASSERT_TRUE((*window)->finish().ok());
    EXPECT_EQ(reported, 23);
}

TEST(FaceWindow, WithoutADisplayItSaysSo) {
    const char* display = std::getenv("DISPLAY");
    const std::string saved = display ? display : "";
    unsetenv("DISPLAY");
    unsetenv("WAYLAND_DISPLAY");
    const Mesh mesh = test::makeCurvedPatch(4);
    const RigRuntime rig = test::buildRuntime(mesh, test::scatteredFeatures(mesh, 4));
    auto window =
        window::FaceWindow::create(rig.tables, mesh.triangles, std::vector<float>(3 * mesh.vertexCount(), 0.5f), preview::PreviewCamera{}, kBackground, {});
    if (display) setenv("DISPLAY", saved.c_str(), 1);
    ASSERT_FALSE(window.ok());
    EXPECT_NE(window.error().message.find("no display"), std::string::npos) << window.error().message;
}

}  // namespace
}  // namespace fd
