#include <facedrive/mesh/mesh_check.h>

#include <facedrive/mesh/seams.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <sstream>
#include <unordered_map>
#include <Eigen/Geometry>

#include <facedrive/core/text_parse.h>
#include <facedrive/mesh/mesh_topology.h>

namespace fd {
namespace {

std::string vertexPlace(const MeshSourceMap* source, int v) {
    std::string place = "vertex " + std::to_string(v);
    if (source && v < static_cast<int>(source->vertexLine.size())) return placeOf(source->file, source->vertexLine[v]) + ": " + place;
    return place;
}

std::string trianglePlace(const MeshSourceMap* source, int f) {
    std::string place = "triangle " + std::to_string(f);
    if (source && f < static_cast<int>(source->triangleLine.size())) return placeOf(source->file, source->triangleLine[f]) + ": face (" + place + ")";
    return place;
}

Error meshError(const std::string& place, const std::string& problem) { return makeError(ErrorCode::InvalidInput, place + ": " + problem); }

}  // namespace

Result<void> checkMesh(const Mesh& mesh, const MeshSourceMap* source) {
    const int nv = mesh.vertexCount();
    if (nv == 0 || mesh.triangleCount() == 0)
        return makeError(ErrorCode::InvalidInput, (source ? source->file + ": " : std::string()) + "mesh has no triangles");
    for (int v = 0; v < nv; ++v)
        if (!mesh.vertices.row(v).allFinite()) return meshError(vertexPlace(source, v), "non-finite coordinate");

    const double diagonal = boundingBoxDiagonal(mesh.vertices);
    const double minArea = 1e-14 * diagonal * diagonal;
    std::vector<int> useCount(nv, 0);
    std::map<std::array<int, 3>, int> seen;
    std::unordered_map<std::uint64_t, int> edgeFaces;
    for (int f = 0; f < mesh.triangleCount(); ++f) {
        std::array<int, 3> t{mesh.triangles(f, 0), mesh.triangles(f, 1), mesh.triangles(f, 2)};
        for (int v : t)
            if (v < 0 || v >= nv)
                return meshError(trianglePlace(source, f),
                                 "vertex index " + std::to_string(v) + " out of range (mesh has " + std::to_string(nv) + " vertices)");
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
            return meshError(trianglePlace(source, f), "degenerate triangle: repeated vertex " + std::to_string(t[0] == t[1] || t[0] == t[2] ? t[0] : t[1]));
        const Eigen::Vector3d a = mesh.vertices.row(t[0]), b = mesh.vertices.row(t[1]), c = mesh.vertices.row(t[2]);
        if (0.5 * (b - a).cross(c - a).norm() <= minArea) return meshError(trianglePlace(source, f), "degenerate triangle: zero area");
        std::array<int, 3> sorted = t;
        std::sort(sorted.begin(), sorted.end());
        if (auto [it, inserted] = seen.emplace(sorted, f); !inserted)
            return meshError(trianglePlace(source, f), "duplicate of " + trianglePlace(source, it->second));
        for (int c2 = 0; c2 < 3; ++c2) {
            const int p = t[c2], q = t[(c2 + 1) % 3];
            const std::uint64_t key = (static_cast<std::uint64_t>(std::max(p, q)) << 32) | static_cast<std::uint64_t>(std::min(p, q));
            if (++edgeFaces[key] > 2)
                return meshError(trianglePlace(source, f),
                                 "non-manifold edge " + std::to_string(p) + "-" + std::to_string(q) + " (shared by more than two triangles)");
        }
        for (int v : t) ++useCount[v];
    }
    for (int v = 0; v < nv; ++v)
        if (useCount[v] == 0) return meshError(vertexPlace(source, v), "isolated vertex (used by no face)");
    return {};
}

MeshReport describeMesh(const Mesh& file) {
    MeshReport report;
    report.vertices = file.vertexCount();
    std::vector<int> component;
    report.componentsAsFile = connectedComponents(file, component);
    const SurfacePoints points = findSurfacePoints(file);
    report.surfacePoints = points.pointCount();
    report.seamPoints = points.seamPoints;
    const Mesh mesh = weldSeams(file, points);
    report.triangles = mesh.triangleCount();
    report.components = connectedComponents(mesh, component);
    report.boundaryLoops = boundaryLoops(mesh);
    for (auto& loop : report.boundaryLoops)
        for (int& v : loop.vertices) v = points.vertexOfPoint[v];
    std::sort(report.boundaryLoops.begin(), report.boundaryLoops.end(), [](const BoundaryLoop& a, const BoundaryLoop& b) { return a.length > b.length; });
    int boundaryEdges = 0;
    for (const auto& loop : report.boundaryLoops) boundaryEdges += static_cast<int>(loop.vertices.size());
    // Each interior edge has two triangle sides, each boundary edge one.
    report.edges = (3 * report.triangles + boundaryEdges) / 2;
    report.eulerCharacteristic = report.surfacePoints - report.edges + report.triangles;
    report.meanEdgeLength = meanEdgeLength(mesh);
    report.boundsMin = mesh.vertices.colwise().minCoeff();
    report.boundsMax = mesh.vertices.colwise().maxCoeff();
    return report;
}

std::string formatMeshReport(const MeshReport& r) {
    std::ostringstream out;
    out << "vertices:         " << r.vertices << '\n';
    if (r.seamPoints > 0)
        out << "seams:            " << r.seamPoints << " points carry " << r.vertices - r.surfacePoints + r.seamPoints
            << " vertices; welded: " << r.surfacePoints << " surface points (topology below is of the welded surface)\n";
    else out << "seams:            none\n";
    out << "triangles:        " << r.triangles << '\n' << "edges:            " << r.edges << '\n' << "components:       " << r.components;
    if (r.componentsAsFile != r.components) out << " (" << r.componentsAsFile << " before welding the seams)";
    out << '\n'
        << "euler char.:      " << r.eulerCharacteristic << '\n'
        << "mean edge length: " << r.meanEdgeLength << '\n'
        << "bounds:           [" << r.boundsMin.x() << ", " << r.boundsMin.y() << ", " << r.boundsMin.z() << "] - [" << r.boundsMax.x() << ", "
        << r.boundsMax.y() << ", " << r.boundsMax.z() << "]\n"
        << "boundary loops:   " << r.boundaryLoops.size() << '\n';
    for (size_t i = 0; i < r.boundaryLoops.size(); ++i) {
        const auto& loop = r.boundaryLoops[i];
        out << "  loop " << i << ": " << loop.vertices.size() << " edges, length " << loop.length << ", starts at vertex " << loop.vertices.front() << '\n';
    }
    return out.str();
}

}  // namespace fd
