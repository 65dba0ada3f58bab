#include <facedrive/numerics/point_matching.h>

#include <cmath>
#include <limits>

#include <facedrive/numerics/point_index.h>

namespace fd {

namespace {

/// ICP from `start`: matches and transform where it stops improving.
PointMatch iterate(const Eigen::MatrixX3d& target, const Eigen::MatrixX3d& source, SimilarityTransform start, double diagonal) {
    PointMatch match;
    SimilarityTransform T = start;  // the transform of this iteration's matches
    Eigen::MatrixX3d moved(source.rows(), 3), from(target.rows(), 3);
    match.sourceOf.assign(static_cast<size_t>(target.rows()), 0);
    double previous = std::numeric_limits<double>::infinity();
    for (int iteration = 0; iteration < 100; ++iteration) {
        for (Eigen::Index i = 0; i < source.rows(); ++i) moved.row(i) = (T.scale * T.rotation * source.row(i).transpose() + T.translation).transpose();
        const PointIndex index(moved);
        std::vector<int> sourceOf(match.sourceOf.size());
        double worst = 0.0, total = 0.0;
        for (Eigen::Index v = 0; v < target.rows(); ++v) {
            double squared = 0.0;
            sourceOf[v] = index.nearest(target.row(v).transpose(), &squared);
            from.row(v) = source.row(sourceOf[v]);
            worst = std::max(worst, std::sqrt(squared)), total += std::sqrt(squared);
        }
        if (total >= previous * (1 - 1e-9)) break;  // no better than the last: keep it
        match.sourceOf = std::move(sourceOf), match.worst = worst, match.transform = T, previous = total;
        if (worst <= 1e-9 * diagonal) break;  // exact
        auto next = umeyama(from, target);
        if (!next) break;
        T = *next;
    }
    return match;
}

}  // namespace

Result<PointMatch> matchPoints(const Eigen::MatrixX3d& target, const Eigen::MatrixX3d& source, double tolerance, const std::string& targetName) {
    if (target.rows() < 3 || source.rows() < 3) return makeError(ErrorCode::InvalidInput, targetName + ": too few points to match");
    const Eigen::RowVector3d targetCentre = target.colwise().mean(), sourceCentre = source.colwise().mean();
    const double targetSpread = std::sqrt((target.rowwise() - targetCentre).rowwise().squaredNorm().mean());
    const double sourceSpread = std::sqrt((source.rowwise() - sourceCentre).rowwise().squaredNorm().mean());
    if (!(targetSpread > 0) || !(sourceSpread > 0)) return makeError(ErrorCode::InvalidInput, targetName + ": the points coincide");
    const double diagonal = (target.colwise().maxCoeff() - target.colwise().minCoeff()).norm();
    // From the identity first, then every other axis-aligned turn (exports swap Y and Z up).
    std::vector<Eigen::Matrix3d> turns{Eigen::Matrix3d::Identity()};
    for (int x = 0; x < 3; ++x)
        for (int y = 0; y < 3; ++y)
            for (int sx : {1, -1})
                for (int sy : {1, -1}) {
                    if (x == y) continue;
                    Eigen::Matrix3d R = Eigen::Matrix3d::Zero();
                    R(x, 0) = sx, R(y, 1) = sy;
                    R.col(2) = R.col(0).cross(R.col(1));
                    if (!R.isIdentity()) turns.push_back(R);
                }
    PointMatch best;
    best.worst = std::numeric_limits<double>::infinity();
    for (const Eigen::Matrix3d& R : turns) {
        SimilarityTransform start;
        start.scale = targetSpread / sourceSpread;
        start.rotation = R;
        start.translation = targetCentre.transpose() - start.scale * R * sourceCentre.transpose();
        PointMatch match = iterate(target, source, start, diagonal);
        if (match.worst < best.worst) best = std::move(match);
        if (best.worst <= tolerance * diagonal) return best;
    }
    return makeError(ErrorCode::InvalidInput, targetName + ": a point stays " + std::to_string(best.worst) +
                                                  " from the nearest of the other set after the best similarity (" + std::to_string(best.worst / diagonal) +
                                                  " of its size; at most " + std::to_string(tolerance) + " matches)");
}

}  // namespace fd
