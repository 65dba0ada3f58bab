#include <facedrive/geodesics/heat_geodesics.h>

#include <algorithm>
#include <cassert>
#include <limits>
#include <optional>

#include <facedrive/mesh/cotan_operators.h>
#include <facedrive/mesh/mesh_topology.h>
#include <facedrive/numerics/sparse_cholesky.h>

namespace fd {
namespace {

/// Sources solved together: bounds memory at #V x this many columns per stage.
constexpr int kSourceBatch = 16;

Eigen::SparseMatrix<double> principalSubmatrix(const Eigen::SparseMatrix<double>& A, const std::vector<int>& rowOf) {
    std::vector<Eigen::Triplet<double>> entries;
    int n = 0;
    for (int v : rowOf) n = std::max(n, v + 1);
    for (int col = 0; col < A.outerSize(); ++col)
        for (Eigen::SparseMatrix<double>::InnerIterator it(A, col); it; ++it)
            if (rowOf[it.row()] >= 0 && rowOf[col] >= 0) entries.emplace_back(rowOf[it.row()], rowOf[col], it.value());
    Eigen::SparseMatrix<double> S(n, n);
    S.setFromTriplets(entries.begin(), entries.end());
    return S;
}

}  // namespace

struct HeatGeodesicSolver::Impl {
    Mesh mesh;
    HeatGeodesicOptions options;
    TriangleGeometry geometry;
    std::vector<int> component;
    std::vector<bool> onBoundary;
    std::vector<int> interiorRow;                 // vertex -> row of the Dirichlet system, -1 on boundary
    std::optional<SparseCholesky> heatNeumann;    // M + tL
    std::optional<SparseCholesky> heatDirichlet;  // (M + tL) restricted to interior vertices
    std::optional<SparseCholesky> poisson;        // L + eps I (constant null space regularised)

    Eigen::MatrixXd heat(const std::vector<int>& sources) const;
};

HeatGeodesicSolver::HeatGeodesicSolver(std::unique_ptr<Impl> impl) : m_impl(std::move(impl)) {}
HeatGeodesicSolver::HeatGeodesicSolver(HeatGeodesicSolver&&) noexcept = default;
HeatGeodesicSolver& HeatGeodesicSolver::operator=(HeatGeodesicSolver&&) noexcept = default;
HeatGeodesicSolver::~HeatGeodesicSolver() = default;

int HeatGeodesicSolver::vertexCount() const { return m_impl->mesh.vertexCount(); }

Result<HeatGeodesicSolver> HeatGeodesicSolver::create(const Mesh& mesh, const HeatGeodesicOptions& options) {
    auto impl = std::make_unique<Impl>();
    impl->mesh = mesh;
    impl->options = options;
    impl->geometry = triangleGeometry(mesh);
    connectedComponents(mesh, impl->component);
    impl->onBoundary = boundaryVertices(mesh);

    const double h = meanEdgeLength(mesh);
    const double acrossInEdges = boundingBoxDiagonal(mesh.vertices) / (500.0 * h);
    const double t = std::max(options.timeFactor, acrossInEdges * acrossInEdges) * h * h;
    const Eigen::SparseMatrix<double> L = cotanLaplacian(mesh);
    Eigen::SparseMatrix<double> M(mesh.vertexCount(), mesh.vertexCount());
    {
        const Eigen::VectorXd mass = lumpedMass(mesh);
        std::vector<Eigen::Triplet<double>> diag;
        for (int v = 0; v < mesh.vertexCount(); ++v) diag.emplace_back(v, v, mass[v]);
        M.setFromTriplets(diag.begin(), diag.end());
    }
    const Eigen::SparseMatrix<double> heatOperator = M + t * L;
    const bool hasBoundary = std::find(impl->onBoundary.begin(), impl->onBoundary.end(), true) != impl->onBoundary.end();
    Eigen::SparseMatrix<double> heatInterior;
    if (options.boundary != HeatBoundary::Neumann && hasBoundary) {
        impl->interiorRow.assign(mesh.vertexCount(), -1);
        int rows = 0;
        for (int v = 0; v < mesh.vertexCount(); ++v)
            if (!impl->onBoundary[v]) impl->interiorRow[v] = rows++;
        if (rows > 0) heatInterior = principalSubmatrix(heatOperator, impl->interiorRow);
    }
    // L is singular (constants); a tiny diagonal shift keeps it SPD without changing the
    // solution beyond an additive constant, which the shift to phi(source) = 0 removes.
    Eigen::SparseMatrix<double> shifted = L;
    const double eps = 1e-10 * L.diagonal().cwiseAbs().maxCoeff();
    for (int v = 0; v < mesh.vertexCount(); ++v) shifted.coeffRef(v, v) += eps;

    // The three factorisations are independent: run them side by side.
    std::optional<Result<SparseCholesky>> neumann, dirichlet, poisson;
#pragma omp parallel sections
    {
#pragma omp section
        neumann.emplace(SparseCholesky::factorise(heatOperator));  // also the fallback for boundary sources
#pragma omp section
        if (heatInterior.rows() > 0) dirichlet.emplace(SparseCholesky::factorise(heatInterior));
#pragma omp section
        poisson.emplace(SparseCholesky::factorise(shifted));
    }
    if (!neumann->ok()) return prefixed(neumann->error(), "heat method: ");
    if (dirichlet && !dirichlet->ok()) return prefixed(dirichlet->error(), "heat method (Dirichlet): ");
    if (!poisson->ok()) return prefixed(poisson->error(), "heat method (Poisson): ");
    impl->heatNeumann.emplace(std::move(neumann->value()));
    if (dirichlet) impl->heatDirichlet.emplace(std::move(dirichlet->value()));
    impl->poisson.emplace(std::move(poisson->value()));
    return HeatGeodesicSolver(std::move(impl));
}

Eigen::MatrixXd HeatGeodesicSolver::Impl::heat(const std::vector<int>& sources) const {
    const int nv = mesh.vertexCount();
    const int k = static_cast<int>(sources.size());
    Eigen::MatrixXd delta = Eigen::MatrixXd::Zero(nv, k);
    for (int s = 0; s < k; ++s) delta(sources[s], s) = 1.0;
    const bool useNeumann = options.boundary != HeatBoundary::Dirichlet || !heatDirichlet;
    Eigen::MatrixXd u = useNeumann ? heatNeumann->solve(delta) : Eigen::MatrixXd::Zero(nv, k);
    if (!heatDirichlet) return u;

    const int interiorCount = static_cast<int>(std::count_if(interiorRow.begin(), interiorRow.end(), [](int r) { return r >= 0; }));
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(interiorCount, k);
    for (int s = 0; s < k; ++s)
        if (interiorRow[sources[s]] >= 0) rhs(interiorRow[sources[s]], s) = 1.0;
    const Eigen::MatrixXd uInterior = heatDirichlet->solve(rhs);
    for (int s = 0; s < k; ++s) {
        // A source on the boundary has no Dirichlet solution (it is clamped to 0).
        if (interiorRow[sources[s]] < 0) {
            if (!useNeumann) u.col(s) = heatNeumann->solve(delta.col(s));
            continue;
        }
        Eigen::VectorXd uD = Eigen::VectorXd::Zero(nv);
        for (int v = 0; v < nv; ++v)
            if (interiorRow[v] >= 0) uD[v] = uInterior(interiorRow[v], s);
        u.col(s) = useNeumann ? Eigen::VectorXd(0.5 * (u.col(s) + uD)) : uD;
    }
    return u;
}

Eigen::MatrixXd HeatGeodesicSolver::distances(const std::vector<int>& sources) const {
    const Impl& im = *m_impl;
    const int nv = im.mesh.vertexCount();
    Eigen::MatrixXd result(nv, static_cast<Eigen::Index>(sources.size()));
    for (size_t begin = 0; begin < sources.size(); begin += kSourceBatch) {
        const std::vector<int> batch(sources.begin() + begin, sources.begin() + std::min(sources.size(), begin + kSourceBatch));
        for ([[maybe_unused]] int s : batch) assert(s >= 0 && s < nv);
        const Eigen::MatrixXd u = im.heat(batch);
        Eigen::MatrixXd div(nv, static_cast<Eigen::Index>(batch.size()));
#pragma omp parallel for schedule(dynamic)
        for (int s = 0; s < static_cast<int>(batch.size()); ++s) div.col(s) = divergenceOfNormalizedGradient(im.mesh, im.geometry, u.col(s));
        // L is positive semi-definite, so L phi = -div gives distance increasing away.
        const Eigen::MatrixXd phi = im.poisson->solve(-div);
        for (size_t s = 0; s < batch.size(); ++s) {
            const int source = batch[s];
            const double offset = phi(source, static_cast<Eigen::Index>(s));
            auto column = result.col(static_cast<Eigen::Index>(begin + s));
            for (int v = 0; v < nv; ++v)
                column[v] = im.component[v] != im.component[source] ? std::numeric_limits<double>::infinity()
                                                                    : std::max(0.0, phi(v, static_cast<Eigen::Index>(s)) - offset);
        }
    }
    return result;
}

}  // namespace fd
