#include <facedrive/io/morph_targets.h>

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace fd {
namespace {

/// Frames used to find the components: all of them up to this many, else evenly spaced
/// ones (the Gram matrix is frames x frames); every frame is still projected.
constexpr int kBasisFrames = 2000;

}  // namespace

Result<MorphTargets> compressToMorphTargets(const std::vector<float>& rest, const std::vector<std::vector<float>>& frames, const MorphTargetOptions& options,
                                            const std::string& name) {
    const int frameCount = static_cast<int>(frames.size());
    const Eigen::Index width = static_cast<Eigen::Index>(rest.size());
    if (frameCount == 0) return makeError(ErrorCode::InvalidInput, name + ": no frames to export");
    for (int t = 0; t < frameCount; ++t)
        if (frames[t].size() != rest.size())
            return makeError(ErrorCode::InvalidInput, name + ": frame " + std::to_string(t) + " has " + std::to_string(frames[t].size() / 3) +
                                                          " vertices, the mesh has " + std::to_string(rest.size() / 3));
    if (options.targets < 0 || options.targets > frameCount)
        return makeError(ErrorCode::InvalidInput, name + ": " + std::to_string(options.targets) + " targets asked for " + std::to_string(frameCount) +
                                                      " frames (at least 1, at most one per frame)");
    if (options.maxTargets < 1) return makeError(ErrorCode::InvalidInput, name + ": at most " + std::to_string(options.maxTargets) + " targets");

    // Displacements from rest, one frame per row.
    const Eigen::Map<const Eigen::RowVectorXf> restRow(rest.data(), width);
    Eigen::MatrixXf d(frameCount, width);
    for (int t = 0; t < frameCount; ++t) d.row(t) = Eigen::Map<const Eigen::RowVectorXf>(frames[t].data(), width) - restRow;
    const double total = d.cast<double>().squaredNorm();

    // Components from the Gram matrix of (a sample of) the frames: S S^T = V L V^T gives
    // the directions u_k = S^T v_k / sqrt(l_k), orthonormal.
    const int step = (frameCount + kBasisFrames - 1) / kBasisFrames;
    std::vector<int> sample;
    for (int t = 0; t < frameCount; t += step) sample.push_back(t);
    Eigen::MatrixXf s(static_cast<Eigen::Index>(sample.size()), width);
    for (size_t i = 0; i < sample.size(); ++i) s.row(static_cast<Eigen::Index>(i)) = d.row(sample[i]);
    const Eigen::MatrixXd gram = (s * s.transpose()).cast<double>();
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(gram);
    const Eigen::VectorXd values = eigen.eigenvalues().reverse();
    const Eigen::MatrixXd vectors = eigen.eigenvectors().rowwise().reverse();
    int available = 0;
    while (available < values.size() && values[available] > 1e-12 * std::max(values[0], 0.0)) ++available;
    const int cap = options.targets > 0 ? options.targets : options.maxTargets;
    const int kMax = std::min(available, cap);
    Eigen::MatrixXf basis(kMax, width);
    for (int k = 0; k < kMax; ++k) basis.row(k) = (vectors.col(k).cast<float>().transpose() * s) / static_cast<float>(std::sqrt(values[k]));

    // Every frame projected; the unexplained motion of the first K components follows
    // from what each component explains (orthonormal directions), to choose K.
    const Eigen::MatrixXf c = d * basis.transpose();
    const auto unexplainedWith = [&](int k) {
        if (total <= 0.0) return 0.0;
        const double explained = k > 0 ? c.leftCols(k).cast<double>().squaredNorm() : 0.0;
        return std::sqrt(std::max(0.0, total - explained) / total);
    };
    int k = kMax;
    if (options.targets == 0)
        for (k = 0; k < kMax && unexplainedWith(k) > options.maxUnexplained; ++k) {}
    MorphTargets result;
    result.targets = basis.topRows(k);
    result.coefficients = c.leftCols(k);
    // Reported from the residual itself: total - explained loses what float rounding keeps.
    double residual = 0.0;
    for (int t = 0; t < frameCount; ++t) residual += (d.row(t) - result.coefficients.row(t) * result.targets).cast<double>().squaredNorm();
    result.unexplained = total > 0.0 ? std::sqrt(residual / total) : 0.0;
    return result;
}

}  // namespace fd
