#include <facedrive/precompute/biharmonic_weights.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include <Eigen/SparseCore>

#include <facedrive/mesh/cotan_operators.h>
#include <facedrive/mesh/mesh_topology.h>
#include <facedrive/mesh/prolongation.h>
#include <facedrive/numerics/sparse_cholesky.h>
#include <facedrive/runtime/rbf_kernels.h>

namespace fd {
namespace {

/// Weight columns solved per pass: enough for the solver's threads, few enough that a
/// million-vertex mesh needs only #V x 16 doubles at a time.
constexpr Eigen::Index kColumnsPerPass = 16;

double meanNearestFeatureDistance(const Mesh& mesh, const std::vector<int>& featureVertices) {
    Eigen::MatrixX3d points(static_cast<Eigen::Index>(featureVertices.size()), 3);
    for (size_t i = 0; i < featureVertices.size(); ++i) points.row(static_cast<Eigen::Index>(i)) = mesh.vertices.row(featureVertices[i]);
    return nearestNeighborRadii(pairwiseDistances(points)).mean();
}

/// Keeps the K weights of largest magnitude seen so far for one vertex.
void offerWeight(int* feature, double* weight, int candidate, double value) {
    int smallest = 0;
    for (int k = 1; k < kBiharmonicWeightsPerVertex; ++k)
        if (std::abs(weight[k]) < std::abs(weight[smallest])) smallest = k;
    if (std::abs(value) > std::abs(weight[smallest])) feature[smallest] = candidate, weight[smallest] = value;
}

/// The weights of `coarse` (#coarse x n, every feature's column) read at each fine
/// vertex, the K of largest magnitude kept.
void prolongWeights(const Eigen::MatrixXd& coarse, const Prolongation& toFiner, std::vector<int>& feature, std::vector<double>& weight) {
    const int n = static_cast<int>(coarse.cols()), K = std::min(n, kBiharmonicWeightsPerVertex);
    feature.assign(static_cast<size_t>(toFiner.fineCount()) * kBiharmonicWeightsPerVertex, 0);
    weight.assign(feature.size(), 0.0);
#pragma omp parallel
    {
        Eigen::RowVectorXd row(n);
        std::vector<int> order(static_cast<size_t>(n));
#pragma omp for schedule(static)
        for (int v = 0; v < toFiner.fineCount(); ++v) {
            const auto& c = toFiner.corners(v);
            const auto& w = toFiner.weights(v);
            row = w[0] * coarse.row(c[0]) + w[1] * coarse.row(c[1]) + w[2] * coarse.row(c[2]);
            for (int i = 0; i < n; ++i) order[i] = i;
            std::nth_element(order.begin(), order.begin() + (K - 1), order.end(), [&row](int a, int b) { return std::abs(row[a]) > std::abs(row[b]); });
            const size_t slot = static_cast<size_t>(v) * kBiharmonicWeightsPerVertex;
            for (int k = 0; k < K; ++k) feature[slot + k] = order[k], weight[slot + k] = row[order[k]];
        }
    }
}

}  // namespace

Result<BiharmonicWeights> BiharmonicWeights::compute(const Mesh& mesh, const std::vector<int>& featureVertices, const BiharmonicOptions& options,
                                                     BiharmonicTimings* timings, const Prolongation* toFiner) {
    BiharmonicTimings spent;
    auto start = std::chrono::steady_clock::now();
    const auto lap = [&start](double& into) {
        const auto now = std::chrono::steady_clock::now();
        into = std::chrono::duration<double>(now - start).count();
        start = now;
    };
    const int nv = mesh.vertexCount();
    const Eigen::Index n = static_cast<Eigen::Index>(featureVertices.size());
    if (n == 0) return makeError(ErrorCode::InvalidInput, "biharmonic weights need at least one feature point");
    BiharmonicWeights w;
    // The automatic length needs two features; one alone gets the size of the mesh.
    w.m_length = options.screeningLength > 0 ? options.screeningLength
                 : n > 1                     ? meanNearestFeatureDistance(mesh, featureVertices)
                                             : boundingBoxDiagonal(mesh.vertices);
    if (!(w.m_length > 0)) return makeError(ErrorCode::InvalidInput, "biharmonic screening length must be positive");

    if (!std::isfinite(w.m_length)) {  // unscreened, a component without features has no unique minimiser
        std::vector<int> component;
        std::vector<bool> anchored(static_cast<size_t>(connectedComponents(mesh, component)), false);
        for (int v : featureVertices) anchored[component[v]] = true;
        for (size_t c = 0; c < anchored.size(); ++c)
            if (!anchored[c])
                return makeError(ErrorCode::InvalidInput, "biharmonic weights: connected component " + std::to_string(c) +
                                                              " has no feature points (its motion is undetermined without a finite screening length)");
    }

    const Eigen::SparseMatrix<double> L = cotanLaplacian(mesh);
    const Eigen::VectorXd mass = lumpedMass(mesh);
    Eigen::SparseMatrix<double> Q = L * mass.cwiseInverse().asDiagonal() * L;
    if (std::isfinite(w.m_length)) {
        const double screening = 1.0 / std::pow(w.m_length, 4);
        for (int p = 0; p < nv; ++p) Q.coeffRef(p, p) += screening * mass[p];
    }

    // Split the vertices into features (constrained, c) and the rest (free, f).
    std::vector<int> freeIndex(static_cast<size_t>(nv), -1), featureIndex(static_cast<size_t>(nv), -1);
    for (Eigen::Index i = 0; i < n; ++i) featureIndex[featureVertices[i]] = static_cast<int>(i);
    std::vector<int> freeVertices;
    for (int p = 0; p < nv; ++p)
        if (featureIndex[p] < 0) freeIndex[p] = static_cast<int>(freeVertices.size()), freeVertices.push_back(p);
    const Eigen::Index nf = static_cast<Eigen::Index>(freeVertices.size());
    std::vector<Eigen::Triplet<double>> ff, fc;
    Eigen::MatrixXd Qcc = Eigen::MatrixXd::Zero(n, n);
    for (int col = 0; col < Q.outerSize(); ++col)
        for (Eigen::SparseMatrix<double>::InnerIterator it(Q, col); it; ++it) {
            const int row = static_cast<int>(it.row());
            if (freeIndex[row] >= 0 && freeIndex[col] >= 0) ff.emplace_back(freeIndex[row], freeIndex[col], it.value());
            else if (freeIndex[row] >= 0) fc.emplace_back(freeIndex[row], featureIndex[col], it.value());
            else if (freeIndex[col] < 0) Qcc(featureIndex[row], featureIndex[col]) = it.value();
        }
    Eigen::SparseMatrix<double> Qff(nf, nf), Qfc(nf, n);
    Qff.setFromTriplets(ff.begin(), ff.end());
    Qfc.setFromTriplets(fc.begin(), fc.end());

    // Every column whole when they are carried to a finer mesh, else the K largest per vertex.
    Eigen::MatrixXd columnsForFiner = toFiner ? Eigen::MatrixXd::Zero(nv, n) : Eigen::MatrixXd();
    if (!toFiner) {
        w.m_feature.assign(static_cast<size_t>(nv) * kBiharmonicWeightsPerVertex, 0);
        w.m_weight.assign(static_cast<size_t>(nv) * kBiharmonicWeightsPerVertex, 0.0);
    }
    for (Eigen::Index i = 0; i < n; ++i) {  // a feature vertex follows its feature exactly
        if (toFiner) {
            columnsForFiner(featureVertices[i], i) = 1.0;
            continue;
        }
        w.m_feature[static_cast<size_t>(featureVertices[i]) * kBiharmonicWeightsPerVertex] = static_cast<int>(i);
        w.m_weight[static_cast<size_t>(featureVertices[i]) * kBiharmonicWeightsPerVertex] = 1.0;
    }
    // E(s) = s^T (Qcc + Qcf Wf) s for the minimiser Wf = -Qff^-1 Qfc.
    Eigen::MatrixXd energy = Qcc;
    lap(spent.assemble);
    if (nf > 0) {
        auto factor = SparseCholesky::factorise(Qff);
        lap(spent.factorise);
        if (!factor) return makeError(ErrorCode::Singular, "biharmonic weights: the energy matrix is not positive definite (degenerate triangles?)");
        const Eigen::SparseMatrix<double> Qcf = Qfc.transpose();
        for (Eigen::Index first = 0; first < n; first += kColumnsPerPass) {
            const Eigen::Index width = std::min(kColumnsPerPass, n - first);
            const Eigen::MatrixXd columns = factor->solve(-Eigen::MatrixXd(Qfc.middleCols(first, width)));
            if (!columns.allFinite()) return makeError(ErrorCode::Singular, "biharmonic weights: the solve produced non-finite weights");
            energy.middleCols(first, width) += Qcf * columns;
            if (toFiner) {
                for (Eigen::Index r = 0; r < nf; ++r) columnsForFiner.row(freeVertices[r]).segment(first, width) = columns.row(r);
                continue;
            }
            for (Eigen::Index r = 0; r < nf; ++r) {
                const size_t slot = static_cast<size_t>(freeVertices[r]) * kBiharmonicWeightsPerVertex;
                for (Eigen::Index c = 0; c < width; ++c) offerWeight(&w.m_feature[slot], &w.m_weight[slot], static_cast<int>(first + c), columns(r, c));
            }
        }
    }
    w.m_energy = SubsetSolver(0.5 * (energy + energy.transpose()));  // symmetric up to rounding
    if (toFiner) prolongWeights(columnsForFiner, *toFiner, w.m_feature, w.m_weight);
    lap(spent.solve);
    if (timings) *timings = spent;
    return w;
}

void BiharmonicWeights::spreadToVertices(const SurfacePoints& points) {
    m_feature = fd::spreadToVertices(m_feature, points, kBiharmonicWeightsPerVertex);
    m_weight = fd::spreadToVertices(m_weight, points, kBiharmonicWeightsPerVertex);
}

}  // namespace fd
