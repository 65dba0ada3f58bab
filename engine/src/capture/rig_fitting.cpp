#include <facedrive/capture/rig_fitting.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <facedrive/core/quoted_text.h>
#include <facedrive/mesh/mesh_topology.h>
#include <facedrive/mesh/seams.h>
#include <facedrive/mesh/surface_query.h>
#include <facedrive/numerics/point_index.h>
#include <facedrive/runtime/vertex_normals.h>

namespace fd {
namespace {

/// Mean distance from each point to its nearest other point.
double meanNearestSpacing(const Eigen::MatrixX3d& cloud) {
    double sum = 0;
    for (Eigen::Index i = 0; i < cloud.rows(); ++i) {
        double best = std::numeric_limits<double>::infinity();
        for (Eigen::Index j = 0; j < cloud.rows(); ++j)
            if (j != i) best = std::min(best, (cloud.row(i) - cloud.row(j)).squaredNorm());
        sum += std::sqrt(best);
    }
    return sum / static_cast<double>(cloud.rows());
}

/// The side the face looks to: the cloud's thinnest principal axis, signed so that the
/// markers further from the axis lie further back (a face is a cap, bulging forwards).
Eigen::Vector3d cloudFront(const Eigen::MatrixX3d& cloud) {
    const Eigen::MatrixX3d centered = cloud.rowwise() - cloud.colwise().mean();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(centered.transpose() * centered);
    Eigen::Vector3d front = eigen.eigenvectors().col(0);
    const Eigen::VectorXd along = centered * front;
    const Eigen::VectorXd away = (centered - along * front.transpose()).rowwise().norm();
    if ((away.array() - away.mean()).matrix().dot((along.array() - along.mean()).matrix()) > 0) front = -front;
    return front;
}

/// The 24 rotations that map axes onto axes.
std::vector<Eigen::Matrix3d> axisRotations() {
    std::vector<Eigen::Matrix3d> rotations;
    const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    for (const auto& p : perms)
        for (int signs = 0; signs < 8; ++signs) {
            Eigen::Matrix3d R = Eigen::Matrix3d::Zero();
            for (int r = 0; r < 3; ++r) R(r, p[r]) = (signs >> r) & 1 ? -1.0 : 1.0;
            if (R.determinant() > 0) rotations.push_back(R);
        }
    return rotations;
}

/// Residuals count up to this many marker spacings: a marker off the skin costs the same
/// wherever the face is placed, every misfit of one on the skin counts.
constexpr double kScoreCap = 0.5;

/// Another orientation than the conventional one wins only with a score this much lower.
constexpr double kClearlyBetter = 0.7;

struct Candidate {
    SimilarityTransform transform;
    double score = std::numeric_limits<double>::infinity();  ///< trimmed residual in marker spacings
};

/// One step of trimmed closest-point alignment with scale, minimising over the kept
/// markers the distance to each partner's tangent plane plus a small share of the distance
/// to the partner itself (point-to-plane converges where point-to-point crawls along the
/// surface; the small share keeps flat patches from sliding freely). Linearised in a
/// rotation w, a translation d and a relative scale change z about the points' centroid.
SimilarityTransform alignStep(const SimilarityTransform& T, const Eigen::MatrixX3d& cloud, const Eigen::MatrixX3d& partners, const Eigen::MatrixX3d& normals,
                              const std::vector<Eigen::Index>& kept) {
    constexpr double kPointShare = 0.1;
    Eigen::MatrixX3d y(static_cast<Eigen::Index>(kept.size()), 3);
    for (size_t k = 0; k < kept.size(); ++k) y.row(k) = T.apply(cloud.row(kept[k]));
    const Eigen::RowVector3d centroid = y.colwise().mean();
    Eigen::Matrix<double, 7, 7> A = Eigen::Matrix<double, 7, 7>::Zero();
    Eigen::Matrix<double, 7, 1> b = Eigen::Matrix<double, 7, 1>::Zero();
    auto addRow = [&](const Eigen::Matrix<double, 1, 7>& row, double rhs) {
        A += row.transpose() * row;
        b += row.transpose() * rhs;
    };
    for (size_t k = 0; k < kept.size(); ++k) {
        const Eigen::Vector3d q = (y.row(k) - centroid).transpose(), n = normals.row(kept[k]).transpose();
        const Eigen::Vector3d e = y.row(k).transpose() - partners.row(kept[k]).transpose();
        Eigen::Matrix<double, 1, 7> plane;
        plane << q.cross(n).transpose(), n.transpose(), n.dot(q);
        addRow(plane, -n.dot(e));
        for (int c = 0; c < 3; ++c) {  // d/dw of (w x q)_c, d/dd, d/dz
            Eigen::Matrix<double, 1, 7> point = Eigen::Matrix<double, 1, 7>::Zero();
            const Eigen::Vector3d unit = Eigen::Vector3d::Unit(c);
            point.head<3>() = q.cross(unit).transpose();
            point(3 + c) = 1.0;
            point(6) = q[c];
            addRow(std::sqrt(kPointShare) * point, -std::sqrt(kPointShare) * e[c]);
        }
    }
    const Eigen::Matrix<double, 7, 1> x = A.ldlt().solve(b);
    const Eigen::Vector3d w = x.head<3>(), d = x.segment<3>(3);
    const double growth = 1.0 + x(6);
    const Eigen::Matrix3d Rw = w.norm() > 0 ? Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix() : Eigen::Matrix3d::Identity();
    // y' = growth Rw (y - c) + c + d, applied to y = s R x + t.
    SimilarityTransform next;
    next.scale = growth * T.scale;
    next.rotation = Rw * T.rotation;
    next.translation = growth * Rw * (T.translation - centroid.transpose()) + centroid.transpose() + d;
    return next;
}

/// Trimmed closest-point refinement of a similarity (the furthest tenth of the markers left
/// out of each step), its scale kept in [minScale, maxScale]. The score is the RMS of the
/// residuals in marker spacings, each capped at kScoreCap; infinite when the markers face
/// away from the surface they lie on (inside out).
Candidate refine(const SurfaceQuery& surface, const Eigen::MatrixX3d& cloud, const Eigen::Vector3d& front, double spacing, SimilarityTransform T,
                 int iterations, double minScale, double maxScale) {
    const Eigen::Index m = cloud.rows();
    const Eigen::Index kept = std::max<Eigen::Index>(3, (m * 9 + 9) / 10);
    std::vector<double> residual(static_cast<size_t>(m));
    std::vector<Eigen::Index> order(static_cast<size_t>(m));
    Eigen::MatrixX3d partners(m, 3), partnerNormals(m, 3);
    std::vector<int> partnerPoint(static_cast<size_t>(m));
    auto match = [&] {
        for (Eigen::Index i = 0; i < m; ++i) {
            const Eigen::Vector3d q = T.apply(cloud.row(i)).transpose();
            Eigen::Vector3d normal;
            partners.row(i) = surface.closest(q, &partnerPoint[i], &normal).transpose();
            partnerNormals.row(i) = normal.transpose();
            residual[i] = (partners.row(i).transpose() - q).norm();
        }
        for (Eigen::Index i = 0; i < m; ++i) order[i] = i;
        std::sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) { return residual[a] < residual[b]; });
    };
    for (int it = 0; it < iterations; ++it) {
        match();
        SimilarityTransform next = alignStep(T, cloud, partners, partnerNormals, std::vector<Eigen::Index>(order.begin(), order.begin() + kept));
        if (!next.translation.allFinite() || !next.rotation.allFinite() || !(next.scale > 0)) break;
        next.scale = std::clamp(next.scale, minScale, maxScale);
        const double change =
            (next.translation - T.translation).norm() / (spacing * T.scale) + (next.rotation - T.rotation).norm() + std::abs(next.scale / T.scale - 1.0);
        T = next;
        if (change < 1e-10) break;
    }
    match();
    Candidate c{T, 0.0};
    double facing = 0;
    for (Eigen::Index i = 0; i < m; ++i) {
        const double r = std::min(residual[i] / (spacing * T.scale), kScoreCap);
        c.score += r * r;
    }
    for (Eigen::Index k = 0; k < kept; ++k) facing += surface.normals.row(partnerPoint[order[k]]).dot((T.rotation * front).transpose());
    c.score = std::sqrt(c.score / static_cast<double>(m));
    if (facing / static_cast<double>(kept) < 0.2) c.score = std::numeric_limits<double>::infinity();
    return c;
}

/// The rotation taking the capture's conventional frame (its up axis, and the cloud's
/// front made orthogonal to it) onto the mesh's (+Y up, +Z out of the face).
std::optional<Eigen::Matrix3d> conventionalRotation(const Eigen::Vector3d& front, const Eigen::Vector3d& captureUp) {
    const Eigen::Vector3d up = captureUp.normalized();
    Eigen::Vector3d level = front - front.dot(up) * up;  // the direction the face looks, level
    if (level.norm() < 0.3) return std::nullopt;         // looking up or down: no level front
    level.normalize();
    Eigen::Matrix3d fromCapture;
    fromCapture << up.cross(level), up, level;  // columns: capture right, up, front
    return fromCapture.transpose();             // onto the mesh's +X right, +Y up, +Z front
}

/// Starts for the search: orientations (the conventional one, then the 24 axis-aligned
/// ones), a ladder of scales, and the cloud's most frontal marker on a few of the mesh's
/// extreme points in the direction the cloud then faces; the best few of each kind refined
/// further. A smooth head fits a face cloud nearly as well turned or on its back, so the
/// conventional orientation is kept unless another fits clearly better.
std::pair<Candidate, int> searchAlignment(const SurfaceQuery& surface, const Eigen::MatrixX3d& cloud, const Eigen::Vector3d& front, double spacing,
                                          const Eigen::Vector3d& captureUp, int iterations) {
    const Eigen::RowVector3d centroid = cloud.colwise().mean();
    Eigen::Index apex = 0;
    ((cloud.rowwise() - centroid) * front).maxCoeff(&apex);
    const double meshSize = boundingBoxDiagonal(surface.mesh.vertices), cloudSize = boundingBoxDiagonal(cloud);
    const double ratio = meshSize / cloudSize;  // the cloud covers a face: part of the mesh, or all of it
    std::vector<double> scales;
    for (double f : {0.15, 0.2, 0.27, 0.36, 0.48, 0.64, 0.85, 1.1}) scales.push_back(f * ratio);
    if (1.0 > 0.12 * ratio && 1.0 < 1.2 * ratio) scales.push_back(1.0);  // the units as the files say

    std::vector<Eigen::Matrix3d> rotations;
    const std::optional<Eigen::Matrix3d> conventional = conventionalRotation(front, captureUp);
    if (conventional) rotations.push_back(*conventional);
    for (const Eigen::Matrix3d& R : axisRotations()) rotations.push_back(R);
    struct Start {
        SimilarityTransform transform;
        double minScale, maxScale;
        bool conventional;
    };
    std::vector<Start> starts;
    for (size_t r = 0; r < rotations.size(); ++r) {
        const Eigen::Matrix3d& R = rotations[r];
        const Eigen::Vector3d dir = R * front;
        const Eigen::VectorXd height = surface.mesh.vertices * dir;
        std::vector<int> byHeight(static_cast<size_t>(height.size()));
        for (int v = 0; v < static_cast<int>(byHeight.size()); ++v) byHeight[v] = v;
        std::sort(byHeight.begin(), byHeight.end(), [&](int a, int b) { return height[a] > height[b]; });
        std::vector<int> seeds;
        for (int v : byHeight) {
            if (height[v] < height[byHeight.front()] - 0.3 * meshSize || seeds.size() == 3) break;
            bool apart = true;
            for (int s : seeds) apart &= (surface.mesh.vertices.row(v) - surface.mesh.vertices.row(s)).norm() > 0.2 * meshSize;
            if (apart) seeds.push_back(v);
        }
        for (double s : scales)
            for (int seed : seeds) {
                SimilarityTransform T{s, R, Eigen::Vector3d::Zero()};
                T.translation = surface.mesh.vertices.row(seed).transpose() - s * R * cloud.row(apex).transpose();
                starts.push_back({T, 0.7 * s, 1.4 * s, conventional && r == 0});
            }
    }
    std::vector<Candidate> tried(starts.size());
#pragma omp parallel for schedule(dynamic)
    for (int k = 0; k < static_cast<int>(starts.size()); ++k)
        tried[k] = refine(surface, cloud, front, spacing, starts[k].transform, 12, starts[k].minScale, starts[k].maxScale);
    // The best few of each kind, refined to the end.
    std::vector<int> finalists;
    for (bool kind : {true, false}) {
        std::vector<int> rank;
        for (size_t k = 0; k < starts.size(); ++k)
            if (starts[k].conventional == kind) rank.push_back(static_cast<int>(k));
        std::sort(rank.begin(), rank.end(), [&](int a, int b) { return tried[a].score < tried[b].score; });
        rank.resize(std::min<size_t>(rank.size(), 4));
        finalists.insert(finalists.end(), rank.begin(), rank.end());
    }
    std::vector<Candidate> final(finalists.size());
#pragma omp parallel for schedule(dynamic)
    for (int k = 0; k < static_cast<int>(finalists.size()); ++k) {
        const Start& start = starts[finalists[k]];
        final[k] = refine(surface, cloud, front, spacing, tried[finalists[k]].transform, iterations, 0.5 * start.minScale, 1.5 * start.maxScale);
    }
    Candidate bestConventional, bestOther;
    for (size_t k = 0; k < finalists.size(); ++k) {
        Candidate& best = starts[finalists[k]].conventional ? bestConventional : bestOther;
        if (final[k].score < best.score) best = final[k];
    }
    const bool clearlyBetter = bestOther.score < kClearlyBetter * bestConventional.score;
    return {clearlyBetter ? bestOther : bestConventional, static_cast<int>(starts.size())};
}

std::string spacings(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f", value);
    return text;
}

}  // namespace

Result<RigFit> fitMarkersToMesh(const Mesh& mesh, const MarkerSet& capture, const RigFitOptions& options, const std::string& captureName) {
    if (options.frame < 0 || options.frame >= capture.frameCount())
        return makeError(ErrorCode::InvalidInput, captureName + ": frame " + std::to_string(options.frame) + " out of range");
    std::vector<int> markers;
    for (int m = 0; m < capture.markerCount(); ++m)
        if (!capture.missing(options.frame, m)) markers.push_back(m);
    if (markers.size() < 4) return makeError(ErrorCode::InvalidInput, captureName + ": fewer than 4 markers in frame " + std::to_string(options.frame));
    Eigen::MatrixX3d cloud(static_cast<Eigen::Index>(markers.size()), 3);
    for (size_t i = 0; i < markers.size(); ++i) cloud.row(i) = options.unitScale * capture.positions.block<1, 3>(options.frame, 3 * markers[i]);
    const double spacing = meanNearestSpacing(cloud);
    if (!(spacing > 0)) return makeError(ErrorCode::InvalidInput, captureName + ": the markers of frame " + std::to_string(options.frame) + " coincide");

    const SurfaceQuery surface(mesh);
    const Eigen::Vector3d front = cloudFront(cloud);
    RigFit fit;
    Candidate best;
    if (!options.landmarks.empty()) {
        if (options.landmarks.size() < 3) return makeOptionError(ErrorCode::InvalidInput, "landmarks", "at least 3 landmarks are needed");
        Eigen::MatrixX3d from(static_cast<Eigen::Index>(options.landmarks.size()), 3), to(from.rows(), 3);
        for (size_t k = 0; k < options.landmarks.size(); ++k) {
            const Landmark& l = options.landmarks[k];
            const int m = capture.markerIndex(l.label);
            if (m < 0 || capture.missing(options.frame, m))
                return makeOptionError(ErrorCode::InvalidInput, "landmarks", "no marker " + quote(l.label) + " in frame " + std::to_string(options.frame));
            if (!l.point && (l.vertex < 0 || l.vertex >= mesh.vertexCount()))
                return makeOptionError(
                    ErrorCode::InvalidInput, "landmarks",
                    "vertex " + std::to_string(l.vertex) + " out of range (the mesh has " + std::to_string(mesh.vertexCount()) + " vertices, 0-based)");
            if (l.point && !l.point->allFinite())
                return makeOptionError(ErrorCode::InvalidInput, "landmarks", "the point of " + quote(l.label) + " is not finite");
            from.row(k) = options.unitScale * capture.positions.block<1, 3>(options.frame, 3 * m);
            to.row(k) = l.point ? surface.closest(*l.point).transpose() : Eigen::RowVector3d(mesh.vertices.row(l.vertex));
        }
        auto initial = umeyama(from, to);
        if (!initial) return makeOptionError(initial.error().code, "landmarks", initial.error().message);
        best = refine(surface, cloud, front, spacing, *initial, options.iterations, 0.5 * initial->scale, 2.0 * initial->scale);
    } else {
        auto [found, starts] = searchAlignment(surface, cloud, front, spacing, options.captureUp, options.iterations);
        best = found;
        fit.startsTried = starts;
    }
    fit.transform = best.transform;
    fit.markerSpacing = spacing * best.transform.scale;

    // Which markers sit on the skin, and whether the fit can be trusted at all.
    std::vector<double> residual(static_cast<size_t>(cloud.rows()));
    std::vector<Eigen::Vector3d> onSurface(residual.size());
    std::vector<double> onSkin;
    for (Eigen::Index i = 0; i < cloud.rows(); ++i) {
        const Eigen::Vector3d q = fit.transform.apply(cloud.row(i)).transpose();
        onSurface[i] = surface.closest(q);
        residual[i] = (onSurface[i] - q).norm();
        if (residual[i] <= options.offSkinSpacing * fit.markerSpacing) onSkin.push_back(residual[i] / fit.markerSpacing);
    }
    std::sort(onSkin.begin(), onSkin.end());
    const double median = onSkin.empty() ? std::numeric_limits<double>::infinity() : onSkin[onSkin.size() / 2];
    if (2 * onSkin.size() < static_cast<size_t>(cloud.rows()) || !(median <= options.poorFitSpacing))
        return makeOptionError(ErrorCode::InvalidInput, "landmarks",
                               captureName + ": the markers of frame " + std::to_string(options.frame) + " do not fit the mesh (" +
                                   std::to_string(onSkin.size()) + " of " + std::to_string(cloud.rows()) + " on the skin, median distance " + spacings(median) +
                                   " marker spacings from the surface after the best alignment); place three or more markers by hand");
    std::map<int, std::string> onPoint;
    for (Eigen::Index i = 0; i < cloud.rows(); ++i) {
        const std::string& label = capture.labels[markers[i]];
        if (residual[i] > options.offSkinSpacing * fit.markerSpacing) {
            fit.offSkin.push_back(label);
            fit.offSkinResiduals.push_back(residual[i]);
            continue;
        }
        const int point = surface.index.nearest(onSurface[i]);
        if (auto [it, inserted] = onPoint.emplace(point, label); !inserted)
            return makeOptionError(ErrorCode::InvalidInput, "landmarks",
                                   captureName + ": markers " + quote(it->second) + " and " + quote(label) + " both land on vertex " +
                                       std::to_string(surface.points.vertexOfPoint[point]) +
                                       " (the mesh is too coarse there, or the alignment failed: place markers by hand)");
        fit.features.push_back({label, surface.points.vertexOfPoint[point]});
        fit.residuals.push_back(residual[i]);
    }
    return fit;
}

}  // namespace fd
