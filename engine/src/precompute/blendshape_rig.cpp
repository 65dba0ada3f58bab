#include <facedrive/precompute/blendshape_rig.h>

#include <set>

#include <facedrive/core/quoted_text.h>
#include <facedrive/mesh/mesh_topology.h>

namespace fd {

Result<BlendshapeReport> addBlendshapes(RigRuntime& runtime, const SurfacePoints& points, const BlendshapeSet& set) {
    const Mesh& mesh = runtime.mesh;
    const int V = mesh.vertexCount(), K = static_cast<int>(set.names.size()), n = runtime.featureCount();
    const std::string source = set.source.empty() ? "the blendshapes" : set.source;
    if (K == 0) return makeError(ErrorCode::InvalidInput, source + ": no shapes");
    if (set.deltas.size() != set.names.size())
        return makeError(ErrorCode::InvalidInput,
                         source + ": " + std::to_string(set.names.size()) + " names for " + std::to_string(set.deltas.size()) + " shapes");
    std::set<std::string> seen;
    for (int k = 0; k < K; ++k) {
        const std::string& name = set.names[k];
        if (name.empty()) return makeError(ErrorCode::InvalidInput, source + ": shape " + std::to_string(k) + " has no name");
        if (!seen.insert(name).second) return makeError(ErrorCode::InvalidInput, source + ": two shapes are named " + quote(name));
        if (set.deltas[k].rows() != V)
            return makeError(ErrorCode::InvalidInput,
                             source + ": shape " + quote(name) + " has " + std::to_string(set.deltas[k].rows()) + " vertices, the mesh " + std::to_string(V));
        for (int v = 0; v < V; ++v)
            if (!set.deltas[k].row(v).allFinite())
                return makeError(ErrorCode::InvalidInput,
                                 source + ": shape " + quote(name) + " moves vertex " + std::to_string(v) + " by a value that is not finite");
    }
    BlendshapeReport report;
    report.shapes = K;
    // Welded: the mean delta of each surface point, given to all its vertices.
    BlendshapeSet welded = set;
    const double still = 1e-7 * boundingBoxDiagonal(mesh.vertices);
    if (points.hasSeams()) {
        const int P = points.pointCount();
        std::vector<int> count(P, 0);
        for (int v = 0; v < V; ++v) ++count[points.pointOfVertex[v]];
        std::vector<bool> apart(P, false);
        for (int k = 0; k < K; ++k) {
            Eigen::MatrixX3d mean = Eigen::MatrixX3d::Zero(P, 3);
            for (int v = 0; v < V; ++v) mean.row(points.pointOfVertex[v]) += set.deltas[k].row(v);
            for (int p = 0; p < P; ++p) mean.row(p) /= count[p];
            for (int v = 0; v < V; ++v) {
                const int p = points.pointOfVertex[v];
                if ((set.deltas[k].row(v) - mean.row(p)).norm() > still) apart[p] = true;
                welded.deltas[k].row(v) = mean.row(p);
            }
        }
        for (bool a : apart) report.seamPoints += a;
    }
    BlendshapeBasis& basis = runtime.blendshapes;
    basis.names = set.names;
    basis.featureDeltas.resize(3 * n, K);
    for (int k = 0; k < K; ++k)
        for (int i = 0; i < n; ++i) basis.featureDeltas.block<3, 1>(3 * i, k) = welded.deltas[k].row(runtime.features[i].vertex).transpose();
    report.silent = silentShapes(welded, mesh, runtime.features);
    basis.finish();

    // The evaluators' table: per block of vertices, the shapes that move one of them.
    BlendshapeTable& table = runtime.tables.blendshapes;
    table = BlendshapeTable{};
    table.shapeCount = K;
    const int blocks = (V + kBlendshapeBlock - 1) / kBlendshapeBlock;
    table.blockStart.push_back(0);
    for (int b = 0; b < blocks; ++b) {
        const int first = b * kBlendshapeBlock, count = std::min(kBlendshapeBlock, V - first);
        for (int k = 0; k < K; ++k) {
            if (!(welded.deltas[k].middleRows(first, count).rowwise().norm().maxCoeff() > still)) continue;
            const size_t e = table.entryShape.size();
            table.entryShape.push_back(static_cast<uint32_t>(k));
            table.entryDelta.resize((e + 1) * 3 * kBlendshapeBlock, 0.0f);
            for (int i = 0; i < count; ++i)
                for (int c = 0; c < 3; ++c) table.entryDelta[blendDeltaIndex(e, i, c)] = static_cast<float>(welded.deltas[k](first + i, c));
        }
        table.blockStart.push_back(static_cast<uint32_t>(table.entryShape.size()));
    }
    report.tableEntries = table.entryCount();
    report.fill = static_cast<double>(table.entryCount()) / (static_cast<double>(blocks) * K);
    return report;
}

std::vector<std::string> silentShapes(const BlendshapeSet& set, const Mesh& mesh, const std::vector<FeaturePoint>& features) {
    std::vector<std::string> silent;
    const double still = 1e-7 * boundingBoxDiagonal(mesh.vertices);
    for (size_t k = 0; k < set.names.size(); ++k) {
        double moves = 0;
        for (const FeaturePoint& f : features) moves = std::max(moves, set.deltas[k].row(f.vertex).norm());
        if (!(moves > still)) silent.push_back(set.names[k]);
    }
    return silent;
}

}  // namespace fd
