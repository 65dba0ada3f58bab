// The preview renderer on the real device (lavapipe in CI), validation layer on:
// projection geometry against the analytic silhouette of a sphere, depth testing, and
// lighting that scales colours without changing their hue.
#include <facedrive/preview/preview_renderer.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <facedrive/runtime/vertex_normals.h>
#include <facedrive/toolkit/procedural_mesh.h>
#include "support/vulkan_environment.h"

namespace fd {
namespace {

using test::expectNoValidationMessages;
using test::vulkanDevice;

const Eigen::Vector3f kBackground(0.1f, 0.1f, 0.1f);

std::vector<float> floats(const Eigen::MatrixX3d& m) {
    std::vector<float> out(static_cast<size_t>(m.size()));
    for (Eigen::Index r = 0; r < m.rows(); ++r)
        for (int c = 0; c < 3; ++c) out[3 * r + c] = static_cast<float>(m(r, c));
    return out;
}

std::vector<float> normalsOf(const Mesh& mesh, const std::vector<float>& positions) {
    std::vector<float> normals(positions.size());
    computeVertexNormals(positions.data(), buildVertexFanTable(mesh.triangles, mesh.vertexCount()), mesh.vertexCount(), normals.data());
    return normals;
}

bool isBackground(const preview::RgbaImage& image, size_t pixel) {
    for (int c = 0; c < 3; ++c)
        if (std::abs(image.pixels[4 * pixel + c] - std::lround(255 * kBackground[c])) > 1) return false;
    return true;
}

preview::RgbaImage render(const Mesh& mesh, const std::vector<float>& colors, const preview::PreviewCamera& camera, int size) {
    auto renderer = preview::PreviewRenderer::create(*vulkanDevice(), size, size, mesh.triangles, mesh.vertexCount());
    EXPECT_TRUE(renderer.ok()) << renderer.error().message;
    const std::vector<float> positions = floats(mesh.vertices);
    auto image = (*renderer)->render(positions.data(), normalsOf(mesh, positions).data(), colors.data(), camera, kBackground);
    EXPECT_TRUE(image.ok()) << image.error().message;
    return *image;
}

TEST(PreviewRenderer, SphereCoversItsAnalyticDisc) {
    FD_REQUIRE_VULKAN();
    const double radius = 1.0, distance = 5.0;
    const float fov = 0.6f;
    const Mesh sphere = toolkit::makeIcosphere(radius, 5);  // 10,242 vertices: the polygon's area is within 0.1% of the sphere's
    const int size = 400;
    const auto camera = preview::lookAt({0, 0, float(distance)}, {0, 0, 0}, fov, 1.0f, 0.1f, 20.0f);
    const preview::RgbaImage image = render(sphere, std::vector<float>(3 * sphere.vertexCount(), 0.8f), camera, size);
    size_t covered = 0;
    for (size_t p = 0; p < static_cast<size_t>(size) * size; ++p) covered += !isBackground(image, p);
    // The silhouette cone has half-angle asin(r/d); on the image plane, radius f tan(that).
    const double pixelsPerUnit = size / 2.0 / std::tan(fov / 2.0);
    const double discRadius = pixelsPerUnit * std::tan(std::asin(radius / distance));
    const double expected = std::numbers::pi * discRadius * discRadius;
    EXPECT_NEAR(covered / expected, 1.0, 0.01) << covered << " pixels, disc " << expected;
    expectNoValidationMessages();
}

/// A closed cube of side 2 with separate vertices per face, its +X face red, the rest grey.
struct ColoredCube {
    Mesh mesh;
    std::vector<float> colors;
};
ColoredCube makeCube() {
    ColoredCube cube;
    cube.mesh.vertices.resize(24, 3);
    cube.mesh.triangles.resize(12, 3);
    int v = 0, t = 0;
    for (int axis = 0; axis < 3; ++axis)
        for (int sign : {1, -1}) {
            const int u = (axis + 1) % 3, w = (axis + 2) % 3;
            const double corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
            for (const auto& c : corners) {
                Eigen::RowVector3d p;
                p[axis] = sign, p[u] = c[0] * sign, p[w] = c[1];  // counter-clockwise seen from outside
                cube.mesh.vertices.row(v + (&c - corners)) = p;
                const bool red = axis == 0 && sign == 1;
                cube.colors.insert(cube.colors.end(), {red ? 0.9f : 0.5f, red ? 0.05f : 0.5f, red ? 0.05f : 0.5f});
            }
            cube.mesh.triangles.row(t++) << v, v + 1, v + 2;
            cube.mesh.triangles.row(t++) << v, v + 2, v + 3;
            v += 4;
        }
    return cube;
}

int redPixels(const preview::RgbaImage& image) {
    int red = 0;
    for (size_t p = 0; p < image.pixels.size() / 4; ++p) red += image.pixels[4 * p] > 3 * image.pixels[4 * p + 1] + 20;
    return red;
}

TEST(PreviewRenderer, OneColoredSideShowsOnlyFromItsSide) {
    FD_REQUIRE_VULKAN();
    const ColoredCube cube = makeCube();
    const auto seen = [&](const Eigen::Vector3f& eye) {
        return redPixels(render(cube.mesh, cube.colors, preview::lookAt(eye, {0, 0, 0}, 0.8f, 1.0f, 0.1f, 50.0f), 200));
    };
    EXPECT_GT(seen({8, 1, 2}), 2000);  // the red face, seen from its side
    EXPECT_EQ(seen({-8, 1, 2}), 0);    // behind the cube: depth testing hides it
    EXPECT_EQ(seen({0, 0, 8}), 0);     // edge-on
    expectNoValidationMessages();
}

TEST(PreviewRenderer, LightingScalesColorsWithoutChangingTheirHue) {
    FD_REQUIRE_VULKAN();
    const Mesh sphere = toolkit::makeIcosphere(1.0, 3);
    const Eigen::Vector3f albedo(0.2f, 0.4f, 0.8f);
    std::vector<float> colors;
    for (int p = 0; p < sphere.vertexCount(); ++p) colors.insert(colors.end(), {albedo.x(), albedo.y(), albedo.z()});
    const preview::RgbaImage image = render(sphere, colors, preview::lookAt({1, 2, 4}, {0, 0, 0}, 0.8f, 1.0f, 0.1f, 20.0f), 160);
    int lit = 0;
    for (size_t p = 0; p < image.pixels.size() / 4; ++p) {
        if (isBackground(image, p)) continue;
        const double scale = image.pixels[4 * p + 2] / (255.0 * albedo.z());
        if (image.pixels[4 * p + 2] < 60) continue;  // too dark for 8-bit ratios
        ++lit;
        for (int c = 0; c < 2; ++c) ASSERT_NEAR(image.pixels[4 * p + c], 255.0 * albedo[c] * scale, 1.5) << "pixel " << p;
    }
    EXPECT_GT(lit, 5000);
    expectNoValidationMessages();
}

}  // namespace
}  // namespace fd
