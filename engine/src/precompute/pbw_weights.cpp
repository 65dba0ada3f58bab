#include <facedrive/precompute/pbw_weights.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

namespace fd {

std::vector<int> dominantFeatures(const Eigen::MatrixXd& geodesics) {
    std::vector<int> dominant(static_cast<size_t>(geodesics.rows()));
    for (Eigen::Index p = 0; p < geodesics.rows(); ++p) {
        Eigen::Index best;
        geodesics.row(p).minCoeff(&best);
        dominant[p] = static_cast<int>(best);
    }
    return dominant;
}

std::vector<std::vector<int>> neighboringCells(const Mesh& mesh, const std::vector<int>& dominant, int featureCount) {
    std::vector<std::set<int>> adjacent(static_cast<size_t>(featureCount));
    for (int f = 0; f < mesh.triangleCount(); ++f)
        for (int c = 0; c < 3; ++c) {
            const int a = dominant[mesh.triangles(f, c)], b = dominant[mesh.triangles(f, (c + 1) % 3)];
            if (a != b) adjacent[a].insert(b), adjacent[b].insert(a);
        }
    std::vector<std::vector<int>> result(static_cast<size_t>(featureCount));
    for (int i = 0; i < featureCount; ++i) result[i].assign(adjacent[i].begin(), adjacent[i].end());
    return result;
}

PbwTable computePbwWeights(const Mesh& mesh, const std::vector<int>& featureVertices, const Eigen::MatrixXd& geodesics, const PbwOptions& options) {
    const int nv = mesh.vertexCount();
    const int n = static_cast<int>(featureVertices.size());
    const std::vector<int> dominant = dominantFeatures(geodesics);
    const auto neighbors = neighboringCells(mesh, dominant, n);
    std::vector<int> featureAtVertex(static_cast<size_t>(nv), -1);
    for (int i = 0; i < n; ++i) featureAtVertex[featureVertices[i]] = i;

    auto weightOf = [&](double geodesic, double d) {
        const double x = std::min(1.0, geodesic / d);
        const double w = options.reading == PbwWeightReading::Cos ? std::cos(0.5 * std::numbers::pi * x) : std::sin(0.5 * std::numbers::pi * x);
        return std::clamp(w, 0.0, 1.0);
    };

    PbwTable table;
    table.feature.assign(static_cast<size_t>(nv), {-1, -1, -1});
    table.weight.assign(static_cast<size_t>(nv), {0.0, 0.0, 0.0});
    for (int p = 0; p < nv; ++p) {
        const int f1 = featureAtVertex[p] >= 0 ? featureAtVertex[p] : dominant[p];
        table.feature[p][0] = f1;
        table.weight[p][0] = 1.0;
        if (featureAtVertex[p] >= 0) continue;  // on a feature: angles undefined, F1 alone

        const Eigen::Vector3d P = mesh.vertices.row(p), m1 = mesh.vertices.row(featureVertices[f1]);
        const Eigen::Vector3d toP = P - m1;
        // (angle, feature) of neighbours within pi/2 of P - F1, smallest two kept.
        std::vector<std::pair<double, int>> candidates;
        for (int i : neighbors[f1]) {
            const Eigen::Vector3d toF = mesh.vertices.row(featureVertices[i]).transpose() - m1;
            const double cosTheta = toP.dot(toF) / (toP.norm() * toF.norm());
            const double theta = std::acos(std::clamp(cosTheta, -1.0, 1.0));
            if (theta < 0.5 * std::numbers::pi) candidates.emplace_back(theta, i);
        }
        if (candidates.empty()) continue;  // F1 alone, weight 1
        std::sort(candidates.begin(), candidates.end());
        const int kept = std::min<int>(2, static_cast<int>(candidates.size()));
        // Weighted distance (eq. 5): mean of d_1i cos(theta_i) over the kept neighbours.
        double d = 0.0;
        for (int k = 0; k < kept; ++k) {
            const int i = candidates[k].second;
            d += (mesh.vertices.row(featureVertices[i]) - mesh.vertices.row(featureVertices[f1])).norm() * std::cos(candidates[k].first);
        }
        d /= kept;
        table.weight[p][0] = weightOf(geodesics(p, f1), d);
        for (int k = 0; k < kept; ++k) {
            const int i = candidates[k].second;
            table.feature[p][k + 1] = i;
            table.weight[p][k + 1] = weightOf(geodesics(p, i), d);
        }
    }
    return table;
}

}  // namespace fd
