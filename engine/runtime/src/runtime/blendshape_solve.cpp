#include <facedrive/runtime/blendshape_solve.h>

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

#include <facedrive/core/missing_samples.h>

namespace fd {
namespace {

/// H = D_p^T D_p + regularisers, b = D_p^T s_p + anchors, for the present features.
void assemble(const BlendshapeBasis& basis, const Eigen::MatrixX3d& s, const BlendshapeSolveOptions& o, const Eigen::VectorXd& previous, double sigma,
              BlendshapeScratch& scratch) {
    const int K = basis.shapeCount();
    Eigen::MatrixXd& H = scratch.hessian;
    Eigen::VectorXd& b = scratch.target;
    H = basis.gram;
    Eigen::VectorXd& motion = scratch.motion;
    motion.resize(3 * s.rows());
    for (Eigen::Index i = 0; i < s.rows(); ++i) {
        if (isMissing(s.row(i))) {
            const auto rows = basis.featureDeltas.middleRows(3 * i, 3);  // 3 x K
            H.noalias() -= rows.transpose() * rows;
            motion.segment<3>(3 * i).setZero();
        } else {
            motion.segment<3>(3 * i) = s.row(i).transpose();
        }
    }
    b.noalias() = basis.featureDeltas.transpose() * motion;  // one product: per feature, the products' overhead was most of the solve
    // A hair of ridge always: collinear shapes still give a positive definite system.
    H.diagonal().array() += sigma * (o.l2 + o.temporal + 1e-9);
    for (const auto& [l, r] : basis.mirrorPairs) {
        H(l, l) += sigma * o.symmetry, H(r, r) += sigma * o.symmetry;
        H(l, r) -= sigma * o.symmetry, H(r, l) -= sigma * o.symmetry;
    }
    b.array() -= sigma * o.l1;
    if (o.temporal > 0 && previous.size() == K) b.noalias() += sigma * o.temporal * previous;
}

/// Primal active set for 0 <= w <= 1: solve on the free shapes with the others held at
/// their bound; a step that leaves the box stops at the first bound it meets and holds
/// that shape there; at a feasible point the held shape whose gradient most wants back in
/// is freed. Ends when no held shape wants to move (the KKT conditions hold).
Result<void> activeSet(const BlendshapeSolveOptions& o, double sigma, Eigen::VectorXd& w, BlendshapeScratch& scratch) {
    const Eigen::MatrixXd& H = scratch.hessian;
    const Eigen::VectorXd& b = scratch.target;
    const int K = static_cast<int>(w.size());
    std::vector<signed char>& bound = scratch.bound;
    bound.resize(K);
    scratch.freeShapes.reserve(K);  // once: a frame with more free shapes than any before must not grow it
    for (int k = 0; k < K; ++k) bound[k] = w[k] <= 0.0 ? -1 : w[k] >= 1.0 ? 1 : 0;
    scratch.factor.resize(K, K);
    scratch.rhs.resize(K);
    const double tolerance = 1e-10 * sigma;
    for (scratch.iterations = 0; scratch.iterations < o.maxIterations; ++scratch.iterations) {
        std::vector<int>& F = scratch.freeShapes;
        F.clear();
        for (int k = 0; k < K; ++k)
            if (bound[k] == 0) F.push_back(k);
        const int f = static_cast<int>(F.size());
        // x_F = H_FF^-1 (b_F - H_FB w_B), factorised in place in the top-left of `factor`.
        for (int a = 0; a < f; ++a) {
            double r = b[F[a]];
            for (int k = 0; k < K; ++k)
                if (bound[k] != 0) r -= H(F[a], k) * w[k];
            scratch.rhs[a] = r;
            for (int c = 0; c < f; ++c) scratch.factor(a, c) = H(F[a], F[c]);
        }
        if (f > 0) {
            Eigen::Ref<Eigen::MatrixXd> block = scratch.factor.topLeftCorner(f, f);
            Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(block);
            if (llt.info() != Eigen::Success) return makeError(ErrorCode::Singular, "the blendshape weights' system is not positive definite");
            auto x = scratch.rhs.head(f);
            llt.solveInPlace(x);
        }
        // Step towards x; the first bound met stops it.
        double alpha = 1.0;
        int blocking = -1;
        for (int a = 0; a < f; ++a) {
            const double x = scratch.rhs[a], now = w[F[a]];
            if (x < 0.0 && now - x > 0 && now / (now - x) < alpha) alpha = now / (now - x), blocking = a;
            if (x > 1.0 && x - now > 0 && (1.0 - now) / (x - now) < alpha) alpha = (1.0 - now) / (x - now), blocking = a;
        }
        for (int a = 0; a < f; ++a) w[F[a]] = std::clamp(w[F[a]] + alpha * (scratch.rhs[a] - w[F[a]]), 0.0, 1.0);
        if (blocking >= 0) {
            const int k = F[blocking];
            bound[k] = scratch.rhs[blocking] < 0.0 ? -1 : 1;
            w[k] = bound[k] < 0 ? 0.0 : 1.0;
            continue;
        }
        // Feasible: free the held shape whose gradient points most into the box.
        scratch.gradient.noalias() = H * w;  // then - b: `H * w - b` would make a temporary
        scratch.gradient -= b;
        int release = -1;
        double most = tolerance;
        for (int k = 0; k < K; ++k) {
            const double wants = bound[k] < 0 ? -scratch.gradient[k] : bound[k] > 0 ? scratch.gradient[k] : 0.0;
            if (wants > most) most = wants, release = k;
        }
        if (release < 0) return {};
        bound[release] = 0;
    }
    return {};  // the iteration cap: the last feasible weights
}

/// Projected Gauss-Seidel: each shape in turn to its best value given the others, clamped.
void gaussSeidel(const BlendshapeSolveOptions& o, Eigen::VectorXd& w, BlendshapeScratch& scratch) {
    const Eigen::MatrixXd& H = scratch.hessian;
    const Eigen::VectorXd& b = scratch.target;
    for (scratch.iterations = 0; scratch.iterations < o.maxIterations; ++scratch.iterations) {
        double change = 0.0;
        for (Eigen::Index k = 0; k < w.size(); ++k) {
            const double g = H.col(k).dot(w) - b[k];  // H is symmetric
            const double next = std::clamp(w[k] - g / H(k, k), 0.0, 1.0);
            change = std::max(change, std::abs(next - w[k]));
            w[k] = next;
        }
        if (change < 1e-7) return;
    }
}

}  // namespace

Result<void> solveBlendshapeWeights(const BlendshapeBasis& basis, const Eigen::MatrixX3d& s, const BlendshapeSolveOptions& o, const Eigen::VectorXd& previous,
                                    Eigen::VectorXd& weights, BlendshapeScratch& scratch) {
    const int K = basis.shapeCount();
    if (!(o.l2 >= 0) || !(o.l1 >= 0) || !(o.temporal >= 0) || !(o.symmetry >= 0))
        return makeError(ErrorCode::InvalidInput, "the blendshape regularisers' strengths must be 0 or more");
    if (s.rows() * 3 != basis.featureDeltas.rows())
        return makeError(ErrorCode::InvalidInput,
                         "the frame has " + std::to_string(s.rows()) + " features, the basis " + std::to_string(basis.featureDeltas.rows() / 3));
    const double sigma = basis.scale();
    assemble(basis, s, o, previous, sigma, scratch);
    weights.resize(K);
    if (previous.size() == K) weights = previous.cwiseMax(0.0).cwiseMin(1.0);
    else weights.setZero();
    if (o.solver == BlendshapeSolveOptions::Solver::ProjectedGaussSeidel) {
        gaussSeidel(o, weights, scratch);
        return {};
    }
    return activeSet(o, sigma, weights, scratch);
}

}  // namespace fd
