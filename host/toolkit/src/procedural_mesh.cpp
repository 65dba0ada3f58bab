#include <facedrive/toolkit/procedural_mesh.h>

#include <cmath>
#include <map>
#include <numbers>
#include <vector>

namespace fd::toolkit {
namespace {

Mesh fromLists(const std::vector<Eigen::Vector3d>& vertices, const std::vector<Eigen::Vector3i>& triangles) {
    Mesh mesh;
    mesh.vertices.resize(static_cast<int>(vertices.size()), 3);
    for (size_t v = 0; v < vertices.size(); ++v) mesh.vertices.row(static_cast<int>(v)) = vertices[v];
    mesh.triangles.resize(static_cast<int>(triangles.size()), 3);
    for (size_t f = 0; f < triangles.size(); ++f) mesh.triangles.row(static_cast<int>(f)) = triangles[f];
    return mesh;
}

/// Triangulates a (rows+1) x (cols+1) lattice whose vertex (r, c) has index
/// index(r, c), alternating diagonals so the mesh has no directional bias.
template <class Index>
void latticeTriangles(int rows, int cols, Index index, std::vector<Eigen::Vector3i>& out) {
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const int a = index(r, c), b = index(r, c + 1), d = index(r + 1, c), e = index(r + 1, c + 1);
            if ((r + c) % 2 == 0) {
                out.emplace_back(a, b, e);
                out.emplace_back(a, e, d);
            } else {
                out.emplace_back(a, b, d);
                out.emplace_back(b, e, d);
            }
        }
}

}  // namespace

Mesh makeGrid(int nx, int ny, double width, double height) {
    std::vector<Eigen::Vector3d> v;
    for (int r = 0; r <= ny; ++r)
        for (int c = 0; c <= nx; ++c) v.emplace_back(width * (c / double(nx) - 0.5), height * (r / double(ny) - 0.5), 0.0);
    std::vector<Eigen::Vector3i> t;
    latticeTriangles(
        ny, nx, [&](int r, int c) { return r * (nx + 1) + c; }, t);
    return fromLists(v, t);
}

Mesh makeSlitGrid(int nx, int ny, double width, double height, int slitQuads) {
    const Mesh grid = makeGrid(nx, ny, width, height);
    std::vector<Eigen::Vector3d> v;
    for (int i = 0; i < grid.vertexCount(); ++i) v.push_back(grid.vertices.row(i));
    std::vector<Eigen::Vector3i> kept;
    const int first = nx / 2 - slitQuads / 2;
    for (int f = 0; f < grid.triangleCount(); ++f) {
        const int quad = f / 2, r = quad / nx, c = quad % nx;  // latticeTriangles emits 2 per quad, row-major
        if (!(r == ny / 2 && c >= first && c < first + slitQuads)) kept.push_back(grid.triangles.row(f));
    }
    return fromLists(v, kept);
}

Mesh makeAnnulus(double innerRadius, double outerRadius, int radialSegments, int angularSegments) {
    std::vector<Eigen::Vector3d> v;
    for (int r = 0; r <= radialSegments; ++r) {
        // Geometric spacing keeps triangles near the hole as round as those outside.
        const double radius = innerRadius * std::pow(outerRadius / innerRadius, r / double(radialSegments));
        for (int a = 0; a < angularSegments; ++a) {
            const double angle = 2.0 * std::numbers::pi * a / angularSegments;
            v.emplace_back(radius * std::cos(angle), radius * std::sin(angle), 0.0);
        }
    }
    std::vector<Eigen::Vector3i> t;
    latticeTriangles(
        radialSegments, angularSegments, [&](int r, int a) { return r * angularSegments + a % angularSegments; }, t);
    return fromLists(v, t);
}

Mesh makeIcosphere(double radius, int subdivisions) {
    const double g = (1.0 + std::sqrt(5.0)) / 2.0;
    std::vector<Eigen::Vector3d> v = {{-1, g, 0},  {1, g, 0},  {-1, -g, 0}, {1, -g, 0}, {0, -1, g},  {0, 1, g},
                                      {0, -1, -g}, {0, 1, -g}, {g, 0, -1},  {g, 0, 1},  {-g, 0, -1}, {-g, 0, 1}};
    std::vector<Eigen::Vector3i> t = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                      {3, 9, 4},  {3, 4, 2}, {3, 2, 6}, {3, 6, 8},  {3, 8, 9},   {4, 9, 5}, {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    for (auto& p : v) p.normalize();
    for (int s = 0; s < subdivisions; ++s) {
        std::map<std::pair<int, int>, int> midpoint;
        auto mid = [&](int a, int b) {
            const auto key = std::minmax(a, b);
            auto [it, inserted] = midpoint.emplace(key, static_cast<int>(v.size()));
            if (inserted) v.push_back((v[a] + v[b]).normalized());
            return it->second;
        };
        std::vector<Eigen::Vector3i> next;
        for (const auto& f : t) {
            const int ab = mid(f[0], f[1]), bc = mid(f[1], f[2]), ca = mid(f[2], f[0]);
            next.emplace_back(f[0], ab, ca);
            next.emplace_back(f[1], bc, ab);
            next.emplace_back(f[2], ca, bc);
            next.emplace_back(ab, bc, ca);
        }
        t = std::move(next);
    }
    for (auto& p : v) p *= radius;
    return fromLists(v, t);
}

Mesh makeCylinder(double radius, double height, int angularSegments, int heightSegments) {
    std::vector<Eigen::Vector3d> v;
    for (int h = 0; h <= heightSegments; ++h)
        for (int a = 0; a < angularSegments; ++a) {
            const double angle = 2.0 * std::numbers::pi * a / angularSegments;
            v.emplace_back(radius * std::cos(angle), radius * std::sin(angle), height * h / heightSegments);
        }
    std::vector<Eigen::Vector3i> t;
    latticeTriangles(
        heightSegments, angularSegments, [&](int h, int a) { return h * angularSegments + a % angularSegments; }, t);
    return fromLists(v, t);
}

}  // namespace fd::toolkit
