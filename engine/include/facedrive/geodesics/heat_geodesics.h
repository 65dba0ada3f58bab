#pragma once
/// \file heat_geodesics.h
/// Geodesic distances by the heat method: Crane, Weischedel, Wardetzky, "Geodesics in
/// Heat", ACM TOG 32(5), 2013. Factorise once per mesh, then any number of sources.

#include <memory>
#include <vector>

#include <Eigen/Core>

#include <facedrive/core/result.h>
#include <facedrive/runtime/mesh.h>

namespace fd {

/// How the heat flow treats the mesh boundary (holes). The paper recommends the mean
/// of the Neumann and Dirichlet solutions on meshes with boundary (section 3.2.2).
enum class HeatBoundary { Neumann, Dirichlet, Average };

/// Parameters of the heat method.
struct HeatGeodesicOptions {
    /// t = timeFactor * h^2, h the mean edge length (paper: m = 1). Raised where needed to
    /// (D / (500 h))^2, D the bounding-box diagonal: the implicit heat step decays by about
    /// e^-1 per edge at m = 1, so on meshes more than ~700 edges across the heat would
    /// underflow to 0 in double and leave far vertices without a gradient.
    double timeFactor = 1.0;
    HeatBoundary boundary = HeatBoundary::Average;
};

/// Precomputed heat-method factorisations for one mesh.
class HeatGeodesicSolver {
public:
    /// Builds the operators and factorises them; the mesh must have passed checkMesh.
    static Result<HeatGeodesicSolver> create(const Mesh& mesh, const HeatGeodesicOptions& options = {});

    /// #V x sources.size() distances, column k from vertex sources[k]. Vertices in
    /// another connected component than the source get +infinity. Sources must be
    /// valid vertex indices (asserted; callers validate user input).
    Eigen::MatrixXd distances(const std::vector<int>& sources) const;

    /// The mesh's vertex count.
    int vertexCount() const;

    HeatGeodesicSolver(HeatGeodesicSolver&&) noexcept;
    HeatGeodesicSolver& operator=(HeatGeodesicSolver&&) noexcept;
    ~HeatGeodesicSolver();

private:
    struct Impl;
    explicit HeatGeodesicSolver(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> m_impl;
};

}  // namespace fd
