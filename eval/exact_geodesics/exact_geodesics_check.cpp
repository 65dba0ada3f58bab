// Compares heat-method distances with exact polyhedral geodesics on a mesh.
// Prints mean and 95th-percentile relative error over vertices farther than two mean
// edge lengths from each source, for each boundary condition and time factor.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_shortest_path.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include <facedrive/geodesics/heat_geodesics.h>
#include <facedrive/geodesics/marching_geodesics.h>
#include <facedrive/mesh/mesh_topology.h>
#include <facedrive/mesh/obj_reader.h>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Traits = CGAL::Surface_mesh_shortest_path_traits<Kernel, SurfaceMesh>;
using ShortestPath = CGAL::Surface_mesh_shortest_path<Traits>;

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s MESH.obj [source count]\n", argv[0]);
        return 2;
    }
    auto mesh = fd::loadMesh(argv[1]);
    if (!mesh) {
        std::fprintf(stderr, "%s\n", mesh.error().message.c_str());
        return 1;
    }
    const int sourceCount = argc > 2 ? std::atoi(argv[2]) : 20;
    SurfaceMesh sm;
    std::vector<SurfaceMesh::Vertex_index> handles;
    for (int v = 0; v < mesh->vertexCount(); ++v) handles.push_back(sm.add_vertex({mesh->vertices(v, 0), mesh->vertices(v, 1), mesh->vertices(v, 2)}));
    for (int f = 0; f < mesh->triangleCount(); ++f)
        if (sm.add_face(handles[mesh->triangles(f, 0)], handles[mesh->triangles(f, 1)], handles[mesh->triangles(f, 2)]) == SurfaceMesh::null_face()) {
            std::fprintf(stderr, "CGAL rejected triangle %d (non-manifold or inconsistent orientation)\n", f);
            return 1;
        }
    std::vector<int> sources;
    for (int s = 0; s < sourceCount; ++s) sources.push_back(static_cast<int>((static_cast<long long>(s) * 104729) % mesh->vertexCount()));

    // Exact distances, one shortest-path tree per source.
    std::vector<std::vector<double>> exact(sources.size());
    for (size_t s = 0; s < sources.size(); ++s) {
        ShortestPath sp(sm);
        sp.add_source_point(handles[sources[s]]);
        for (int v = 0; v < mesh->vertexCount(); ++v) exact[s].push_back(sp.shortest_distance_to_source_points(handles[v]).first);
    }
    const double h = fd::meanEdgeLength(*mesh);
    std::printf("%s: %d vertices, %zu sources, distances beyond 2 mean edge lengths (%.4g)\n", argv[1], mesh->vertexCount(), sources.size(), 2 * h);
    std::printf("%-10s %6s %10s %10s %10s\n", "method", "m", "mean_rel", "p95_rel", "max_rel");
    auto report = [&](const char* name, double m, const Eigen::MatrixXd& d) {
        std::vector<double> rel;
        for (size_t s = 0; s < sources.size(); ++s)
            for (int v = 0; v < mesh->vertexCount(); ++v)
                if (exact[s][v] > 2 * h && std::isfinite(exact[s][v])) rel.push_back(std::abs(d(v, s) - exact[s][v]) / exact[s][v]);
        std::sort(rel.begin(), rel.end());
        double mean = 0;
        for (double r : rel) mean += r;
        std::printf("%-10s %6.2f %9.2f%% %9.2f%% %9.2f%%\n", name, m, 100 * mean / rel.size(), 100 * rel[rel.size() * 95 / 100], 100 * rel.back());
    };
    report("marching", 0.0, fd::MarchingGeodesicSolver(*mesh).distances(sources));
    for (auto boundary : {fd::HeatBoundary::Average, fd::HeatBoundary::Neumann, fd::HeatBoundary::Dirichlet})
        for (double m : {0.5, 1.0, 2.0}) {
            auto solver = fd::HeatGeodesicSolver::create(*mesh, {m, boundary});
            const char* name = boundary == fd::HeatBoundary::Average ? "heat-avg" : boundary == fd::HeatBoundary::Neumann ? "heat-neu" : "heat-dir";
            report(name, m, solver->distances(sources));
        }
    return 0;
}
