#include "marker_neighbours.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fd::cleaning {

namespace {

/// Skin stretches between markers on the same side of an opening by less than this.
constexpr double kStretch = 1.5;

/// Row m's `count` smallest finite entries, off the diagonal, smallest first.
std::vector<int> smallest(const Eigen::MatrixXd& d, int m, int count) {
    std::vector<std::pair<double, int>> byDistance;
    for (int o = 0; o < d.cols(); ++o)
        if (o != m && std::isfinite(d(m, o))) byDistance.emplace_back(d(m, o), o);
    const int keep = std::min<int>(count, static_cast<int>(byDistance.size()));
    std::partial_sort(byDistance.begin(), byDistance.begin() + keep, byDistance.end());
    std::vector<int> out;
    for (int i = 0; i < keep; ++i) out.push_back(byDistance[i].second);
    return out;
}

}  // namespace

std::vector<std::vector<int>> chooseNeighbours(const Eigen::MatrixXd& distance, const Eigen::MatrixXd* skin, int count) {
    std::vector<std::vector<int>> out(distance.rows());
    for (int m = 0; m < distance.rows(); ++m) {
        if (skin) out[m] = smallest(*skin, m, count);
        if (static_cast<int>(out[m].size()) < count) out[m] = smallest(distance, m, count);
    }
    return out;
}

Eigen::MatrixXd restDistances(const MarkerSet& take) {
    const int n = take.markerCount(), frames = take.frameCount();
    Eigen::MatrixXd d = Eigen::MatrixXd::Constant(n, n, std::numeric_limits<double>::quiet_NaN());
    for (int m = 0; m < n; ++m)
        for (int o = m + 1; o < n; ++o)
            for (int k = 0; k < frames; ++k)
                if (!take.missing(k, m) && !take.missing(k, o)) {
                    d(m, o) = d(o, m) = (take.positions.block<1, 3>(k, 3 * m) - take.positions.block<1, 3>(k, 3 * o)).norm();
                    break;
                }
    return d;
}

Eigen::MatrixXd stayingNearDistances(const MarkerSet& take, const Eigen::MatrixXd& rest, int candidates) {
    const int n = take.markerCount(), frames = take.frameCount();
    Eigen::MatrixXd d = Eigen::MatrixXd::Constant(n, n, INFINITY);
    std::vector<double> apart;
    for (int m = 0; m < n; ++m)
        for (int o : smallest(rest, m, candidates)) {
            apart.clear();
            for (int k = 0; k < frames; ++k)
                if (!take.missing(k, m) && !take.missing(k, o))
                    apart.push_back((take.positions.block<1, 3>(k, 3 * o) - take.positions.block<1, 3>(k, 3 * m)).norm());
            if (apart.empty()) continue;
            const auto at = apart.begin() + static_cast<long>(0.9 * static_cast<double>(apart.size() - 1));
            std::nth_element(apart.begin(), at, apart.end());
            if (*at <= kStretch * rest(m, o)) d(m, o) = rest(m, o);
        }
    return d;
}

}  // namespace fd::cleaning
