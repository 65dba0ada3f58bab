#include <facedrive/geodesics/geodesics.h>

#include <facedrive/geodesics/marching_geodesics.h>

namespace fd {

Result<Eigen::MatrixXd> computeGeodesics(const Mesh& mesh, const std::vector<int>& sources, const GeodesicOptions& options) {
    if (options.method == GeodesicMethod::Marching) return MarchingGeodesicSolver(mesh).distances(sources);
    auto solver = HeatGeodesicSolver::create(mesh, options.heat);
    if (!solver) return solver.error();
    return solver->distances(sources);
}

}  // namespace fd
