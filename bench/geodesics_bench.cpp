// Prints geodesic precompute and query times (heat method, marching) on procedural meshes.
// Usage: facedrive_geodesics_bench [vertices,...] [sources]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include <facedrive/core/text_parse.h>
#include <facedrive/geodesics/heat_geodesics.h>
#include <facedrive/geodesics/marching_geodesics.h>
#include <facedrive/numerics/sparse_cholesky.h>
#include <facedrive/toolkit/allocator_tuning.h>
#include <facedrive/toolkit/procedural_mesh.h>

namespace {

double secondsSince(std::chrono::steady_clock::time_point start) { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); }

}  // namespace

int main(int argc, char** argv) {
    fd::toolkit::tuneAllocatorForLargeArrays();  // as the facedrive CLI does
    std::vector<int> sizes = {10000, 100000, 1000000};
    int sourceCount = 60;
    if (argc > 1) {
        sizes.clear();
        for (auto field : fd::splitFields(argv[1], ',')) {
            int n = 0;
            if (!fd::parseInt(field, n) || n < 16) {
                std::fprintf(stderr, "bad size '%s'\n", std::string(field).c_str());
                return 2;
            }
            sizes.push_back(n);
        }
    }
    if (argc > 2 && (!fd::parseInt(argv[2], sourceCount) || sourceCount < 1)) {
        std::fprintf(stderr, "bad source count\n");
        return 2;
    }
    std::printf("geodesics: heat method with %s, marching; %u hardware threads, %d sources\n", fd::SparseCholesky::backendName(),
                std::thread::hardware_concurrency(), sourceCount);
    std::printf("%-9s %10s %12s %12s %12s  %s\n", "method", "vertices", "prepare_s", "distances_s", "total_s", "mean relative error vs exact (plane)");
    for (int target : sizes) {
        const int side = static_cast<int>(std::lround(std::sqrt(static_cast<double>(target)))) - 1;
        const fd::Mesh mesh = fd::toolkit::makeGrid(side, side, 1.0, 1.0);
        std::vector<int> sources;
        for (int s = 0; s < sourceCount; ++s) sources.push_back(static_cast<int>((static_cast<long long>(s) * 7919 * 7919) % mesh.vertexCount()));
        // On a plane the geodesic is the Euclidean distance: report the accuracy too.
        auto accuracy = [&](const Eigen::MatrixXd& d) {
            double relativeError = 0.0;
            long count = 0;
            const double h = 1.0 / side;
            for (size_t s = 0; s < sources.size(); ++s)
                for (int v = 0; v < mesh.vertexCount(); ++v) {
                    const double truth = (mesh.vertices.row(v) - mesh.vertices.row(sources[s])).norm();
                    if (truth > 2.0 * h) relativeError += std::abs(d(v, static_cast<Eigen::Index>(s)) - truth) / truth, ++count;
                }
            return 100.0 * relativeError / static_cast<double>(count);
        };
        {
            const auto t0 = std::chrono::steady_clock::now();
            auto solver = fd::HeatGeodesicSolver::create(mesh);
            if (!solver) {
                std::fprintf(stderr, "%s\n", solver.error().message.c_str());
                return 1;
            }
            const double prepare = secondsSince(t0);
            const auto t1 = std::chrono::steady_clock::now();
            const Eigen::MatrixXd d = solver->distances(sources);
            const double query = secondsSince(t1);
            std::printf("%-9s %10d %12.3f %12.3f %12.3f  %.2f%%\n", "heat", mesh.vertexCount(), prepare, query, prepare + query, accuracy(d));
        }
        {
            const auto t0 = std::chrono::steady_clock::now();
            const fd::MarchingGeodesicSolver solver(mesh);
            const double prepare = secondsSince(t0);
            const auto t1 = std::chrono::steady_clock::now();
            const Eigen::MatrixXd d = solver.distances(sources);
            const double query = secondsSince(t1);
            std::printf("%-9s %10d %12.3f %12.3f %12.3f  %.2f%%\n", "marching", mesh.vertexCount(), prepare, query, prepare + query, accuracy(d));
        }
    }
    return 0;
}
