#include <facedrive/precompute/rig.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <unordered_map>

#include <facedrive/core/quoted_text.h>
#include <facedrive/mesh/mesh_check.h>
#include <facedrive/mesh/mesh_simplification.h>
#include <facedrive/mesh/mesh_topology.h>
#include <facedrive/mesh/prolongation.h>
#include <facedrive/precompute/rbf_system.h>
#include "coarse_level.h"

namespace fd {
namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

Result<void> validateFeatures(const Mesh& mesh, const std::vector<FeaturePoint>& features) {
    if (features.size() < 2) return makeError(ErrorCode::InvalidInput, "a rig needs at least 2 feature points, got " + std::to_string(features.size()));
    std::unordered_map<int, const FeaturePoint*> byVertex;
    std::unordered_map<std::string, int> byName;
    for (const FeaturePoint& f : features) {
        if (f.vertex < 0 || f.vertex >= mesh.vertexCount())
            return makeError(ErrorCode::InvalidInput, "feature " + quote(f.name) + ": vertex " + std::to_string(f.vertex) + " out of range (mesh has " +
                                                          std::to_string(mesh.vertexCount()) + " vertices, 0-based)");
        if (!byName.emplace(f.name, f.vertex).second) return makeError(ErrorCode::InvalidInput, "feature " + quote(f.name) + " is defined twice");
        if (auto [it, inserted] = byVertex.emplace(f.vertex, &f); !inserted)
            return makeError(ErrorCode::InvalidInput, "features " + quote(it->second->name) + " and " + quote(f.name) + " are both on vertex " +
                                                          std::to_string(f.vertex) + " (duplicate feature points)");
    }
    const double tolerance = 1e-9 * boundingBoxDiagonal(mesh.vertices);
    for (size_t i = 0; i < features.size(); ++i)
        for (size_t j = i + 1; j < features.size(); ++j)
            if ((mesh.vertices.row(features[i].vertex) - mesh.vertices.row(features[j].vertex)).norm() <= tolerance)
                return makeError(ErrorCode::InvalidInput, "features " + quote(features[i].name) + " and '" + features[j].name +
                                                              "' coincide in space (vertices " + std::to_string(features[i].vertex) + " and " +
                                                              std::to_string(features[j].vertex) + ")");
    return {};
}

template <class T, class Matrix>
std::vector<T> flatten(const Matrix& m) {
    std::vector<T> out(static_cast<size_t>(m.rows() * m.cols()));
    for (Eigen::Index r = 0; r < m.rows(); ++r)
        for (Eigen::Index c = 0; c < m.cols(); ++c) out[static_cast<size_t>(r * m.cols() + c)] = static_cast<T>(m(r, c));
    return out;
}

// The #points x n geodesics of the surface, from the rig's per-vertex copy.
Eigen::MatrixXd geodesicsOnSurface(const Rig& rig) {
    Eigen::MatrixXd g(rig.surfacePoints.pointCount(), rig.geodesics.cols());
    for (int p = 0; p < rig.surfacePoints.pointCount(); ++p) g.row(p) = rig.geodesics.row(rig.surfacePoints.vertexOfPoint[p]);
    return g;
}

RigTables makeTables(const Rig& rig, const RbfSystem& global, const std::optional<RbfSystem>& grbf, const std::optional<BiharmonicWeights>& biharmonic) {
    RigTables t;
    t.vertexCount = rig.runtime.mesh.vertexCount();
    t.featureCount = rig.runtime.featureCount();
    t.restPositions = flatten<float>(rig.restPositions);
    fillPaddedRest(t);
    t.featureRest = flatten<float>(rig.runtime.featureRest);
    t.pbwFeature.resize(static_cast<size_t>(t.vertexCount) * 3);
    t.pbwWeight.resize(static_cast<size_t>(t.vertexCount) * 3);
    for (int p = 0; p < t.vertexCount; ++p)
        for (int k = 0; k < 3; ++k) {
            t.pbwFeature[3 * p + k] = rig.pbw.feature[p][k];
            t.pbwWeight[3 * p + k] = static_cast<float>(rig.pbw.weight[p][k]);
        }
    for (double r : global.radii()) t.globalRadiusSquared.push_back(static_cast<float>(r * r));
    if (grbf) {
        t.grbfDistance = flatten<float>(rig.geodesics);
        for (double r : grbf->radii()) t.grbfRadiusSquared.push_back(static_cast<float>(r * r));
        t.grbfKernel = grbf->kernel();
    }
    if (biharmonic) {
        t.biharmonicFeature = biharmonic->feature();
        t.biharmonicWeight.assign(biharmonic->weight().begin(), biharmonic->weight().end());
    }
    t.vertexFans = buildWeldedVertexFans(rig.runtime.mesh, rig.surfacePoints);
    return t;
}

/// The copy serves the biharmonic weights and, without GRBF, the geodesics.
int pointsToSolve(int points, const RigOptions& options) {
    const bool copyServes = options.buildBiharmonic || !options.buildGrbf;
    return copyServes && options.coarseVertices > 0 && points > options.coarseVertices ? options.coarseVertices : points;
}

/// The stages' expected seconds here (docs/BENCHMARKS.md), for the fractions of progress.
struct StageModel {
    double seconds[7];  // coarsen, geodesics, pbw, rbf, biharmonic, tables, blendshapes
    StageModel(int points, int solved, int features, const RigOptions& options, bool withBlendshapes) : seconds{} {
        const double v = points, s = solved, n = features;
        seconds[0] = solved < points ? 5.8e-6 * v : 0;
        seconds[1] =
            options.buildGrbf || solved == points ? 2.1e-5 * v * n / 60 : 2.1e-5 * s * n / 60 + 5e-6 * v * n / 60;  // the copy's, and PBW's at full resolution
        seconds[2] = 0.3e-6 * v;
        seconds[4] = options.buildBiharmonic ? 6e-5 * s * std::sqrt(s / 1.2e5) : 0;
        seconds[5] = 0.7e-6 * v;
        seconds[6] = withBlendshapes ? 1e-6 * v : 0;
    }
    double fractionBefore(int stage) const {
        double before = 0, all = 0;
        for (int k = 0; k < 7; ++k) (k < stage ? before : all) += seconds[k];
        return before / (before + all);
    }
};

}  // namespace

double estimatePrecomputeBytes(int points, int features, const RigOptions& options) {
    const double solved = pointsToSolve(points, options);
    const double factor = options.buildBiharmonic ? 3730.0 * solved * std::pow(solved / 1e5, 0.07) : 0.0;
    return 31.2 * features * static_cast<double>(points) + factor + 30e6;
}

Result<Rig> Rig::build(const Mesh& mesh, const std::vector<FeaturePoint>& features, const RigOptions& options, const BlendshapeSet* blendshapes) {
    if (auto valid = validateFeatures(mesh, features); !valid) return valid.error();
    Rig rig;
    RigRuntime& runtime = rig.runtime;
    runtime.mesh = mesh;
    runtime.features = features;
    rig.options = options;
    // The precompute runs on the surface (seams welded); its per-point results are spread
    // back to the file's vertices.
    rig.surfacePoints = findSurfacePoints(mesh);
    const SurfacePoints& points = rig.surfacePoints;
    const Mesh surface = weldSeams(mesh, points);
    if (points.hasSeams())
        if (auto welded = checkMesh(surface); !welded)
            return prefixed(welded.error(), "the mesh with its " + std::to_string(points.seamPoints) + " seam points welded: ");
    rig.restPositions.resize(mesh.vertexCount(), 3);
    for (int v = 0; v < mesh.vertexCount(); ++v) rig.restPositions.row(v) = surface.vertices.row(points.pointOfVertex[v]);
    const int n = runtime.featureCount();
    std::vector<int> vertices;  // the features' surface points
    runtime.featureRest.resize(n, 3);
    for (int i = 0; i < n; ++i) {
        vertices.push_back(points.pointOfVertex[features[i].vertex]);
        runtime.featureRest.row(i) = surface.vertices.row(vertices.back());
    }

    const StageModel model(surface.vertexCount(), pointsToSolve(surface.vertexCount(), options), n, options, blendshapes != nullptr);
    const auto stage = [&](int index, const char* name) {
        if (options.progress)
            options.progress({index < 7 ? model.fractionBefore(index) : 1.0, name, surface.vertexCount(), pointsToSolve(surface.vertexCount(), options),
                              estimatePrecomputeBytes(surface.vertexCount(), n, options)});
    };
    stage(0, "simplifying");
    auto start = Clock::now();
    std::optional<CoarseLevel> coarse;
    if (const int target = pointsToSolve(surface.vertexCount(), options); target < surface.vertexCount()) coarse = makeCoarseLevel(surface, vertices, target);
    const Mesh& solved = coarse ? coarse->simplified.mesh : surface;
    const std::vector<int>& solvedFeatures = coarse ? coarse->features : vertices;
    rig.timings.solvedPoints = solved.vertexCount();
    rig.timings.coarsen = coarse ? secondsSince(start) : 0.0;  // 0: no copy made

    stage(1, "geodesics");
    start = Clock::now();
    // GRBF's kernel turns any error of the distances into a large one of the face (carried
    // from a copy of 60k points, a 100k face's moved by 0.25): with it, they are solved at
    // full resolution (docs/MULTILEVEL.md).
    const bool geodesicsOnCopy = coarse && !options.buildGrbf;
    auto geodesics = geodesicsOnCopy ? computeGeodesics(solved, solvedFeatures, options.geodesics) : computeGeodesics(surface, vertices, options.geodesics);
    if (!geodesics) return geodesics.error();
    if (geodesicsOnCopy) {
        *geodesics = coarse->toSurface.apply(*geodesics);
        if (options.geodesics.method == GeodesicMethod::Marching) refineGeodesicsWherePbwReads(surface, vertices, *geodesics);
    }
    runtime.featureGeodesics.resize(n, n);
    for (int i = 0; i < n; ++i) runtime.featureGeodesics.row(i) = geodesics->row(vertices[i]);
    if (points.hasSeams()) {
        rig.geodesics.resize(mesh.vertexCount(), n);
        for (int v = 0; v < mesh.vertexCount(); ++v) rig.geodesics.row(v) = geodesics->row(points.pointOfVertex[v]);
    } else {
        rig.geodesics = std::move(*geodesics);
    }
    rig.timings.geodesics = secondsSince(start);

    stage(2, "PBW weights");
    start = Clock::now();
    if (points.hasSeams()) {
        const PbwTable perPoint = computePbwWeights(surface, vertices, geodesicsOnSurface(rig), options.pbw);
        for (int point : points.pointOfVertex) {
            rig.pbw.feature.push_back(perPoint.feature[point]);
            rig.pbw.weight.push_back(perPoint.weight[point]);
        }
    } else {
        rig.pbw = computePbwWeights(surface, vertices, rig.geodesics, options.pbw);
    }
    rig.timings.pbw = secondsSince(start);

    stage(3, "RBF systems");
    start = Clock::now();
    const Eigen::MatrixXd euclidean = pairwiseDistances(runtime.featureRest);
    auto global = RbfSystem::create(euclidean, nearestNeighborRadii(euclidean), RadialKernel::Multiquadric);
    if (!global) return prefixed(global.error(), "global multiquadric RBF: ");
    runtime.global = global->solver();
    std::optional<RbfSystem> grbf;
    if (options.buildGrbf) {
        if (!runtime.featureGeodesics.allFinite())
            return makeError(ErrorCode::InvalidInput, "GRBF: some feature points lie on different connected components of the mesh");
        // Not symmetrised: the rows must be exactly what the evaluator reads at the
        // feature vertices, so that GRBF interpolates the features exactly.
        const Eigen::MatrixXd& g = runtime.featureGeodesics;
        auto system = RbfSystem::create(g, nearestNeighborRadii(g), options.grbfKernel);
        if (!system) return prefixed(system.error(), "GRBF: ");
        runtime.grbf = system->solver();
        grbf.emplace(std::move(*system));
    }
    rig.timings.rbf = secondsSince(start);

    std::optional<BiharmonicWeights> biharmonic;
    if (options.buildBiharmonic) {
        stage(4, "biharmonic weights");
        start = Clock::now();
        auto weights =
            BiharmonicWeights::compute(solved, solvedFeatures, options.biharmonic, &rig.timings.biharmonicParts, coarse ? &coarse->toSurface : nullptr);
        if (!weights) return weights.error();
        if (points.hasSeams()) weights->spreadToVertices(points);
        runtime.biharmonicEnergy = weights->energy();
        rig.biharmonicScreeningLength = weights->screeningLength();
        biharmonic.emplace(std::move(*weights));
        rig.timings.biharmonic = secondsSince(start);
    }

    stage(5, "tables");
    start = Clock::now();
    runtime.tables = makeTables(rig, *global, grbf, biharmonic);
    rig.timings.tables = secondsSince(start);
    if (blendshapes) {
        stage(6, "blendshapes");
        start = Clock::now();
        auto report = addBlendshapes(runtime, points, *blendshapes);
        if (!report) return report.error();
        rig.blendshapes = std::move(*report);
        rig.timings.blendshapes = secondsSince(start);
    }
    stage(7, "done");
    return rig;
}

}  // namespace fd
