#include "coarse_level.h"

#include <algorithm>

#include <facedrive/geodesics/marching_geodesics.h>
#include <facedrive/mesh/mesh_check.h>
#include <facedrive/precompute/pbw_weights.h>

namespace fd {

std::optional<CoarseLevel> makeCoarseLevel(const Mesh& surface, const std::vector<int>& features, int targetVertices) {
    auto simplified = simplifyMesh(surface, targetVertices, features);
    if (!simplified || !checkMesh(simplified->mesh)) return std::nullopt;
    std::vector<int> coarseFeatures;
    for (int v : features) coarseFeatures.push_back(simplified->coarseVertex[v]);
    Prolongation toSurface(surface, *simplified);
    return CoarseLevel{std::move(*simplified), std::move(coarseFeatures), std::move(toSurface)};
}

void refineGeodesicsWherePbwReads(const Mesh& surface, const std::vector<int>& features, Eigen::MatrixXd& geodesics) {
    const int n = static_cast<int>(features.size());
    const std::vector<int> dominant = dominantFeatures(geodesics);
    const std::vector<std::vector<int>> neighbours = neighboringCells(surface, dominant, n);
    // Feature j is read in its own cell and its neighbours': as far as the farthest
    // point of those, and a quarter more for the cells' edges the carried distances miss.
    std::vector<double> reach(static_cast<size_t>(n), 0.0);
    for (int p = 0; p < surface.vertexCount(); ++p) {
        const int cell = dominant[p];
        if (cell < 0) continue;
        reach[cell] = std::max(reach[cell], geodesics(p, cell));
        for (int j : neighbours[cell]) reach[j] = std::max(reach[j], geodesics(p, j));
    }
    const MarchingGeodesicSolver solver(surface);
#pragma omp parallel for schedule(dynamic)
    for (int j = 0; j < n; ++j) solver.distancesWithin(features[j], 1.25 * reach[j], geodesics.col(j).data());
}

}  // namespace fd
