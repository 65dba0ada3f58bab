#include <facedrive/capture/rigid_markers.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <facedrive/numerics/rigid_alignment.h>

namespace fd {
namespace {

/// 2nd to 98th percentile range of the distance between markers a and b, or infinity.
double distanceRange(const MarkerSet& capture, int a, int b, int minFrames) {
    std::vector<double> d;
    d.reserve(static_cast<size_t>(capture.frameCount()));
    for (int k = 0; k < capture.frameCount(); ++k)
        if (!capture.missing(k, a) && !capture.missing(k, b))
            d.push_back((capture.positions.block<1, 3>(k, 3 * a) - capture.positions.block<1, 3>(k, 3 * b)).norm());
    if (static_cast<int>(d.size()) < minFrames) return std::numeric_limits<double>::infinity();
    std::sort(d.begin(), d.end());
    auto at = [&](double q) { return d[static_cast<size_t>(std::lround(q * (d.size() - 1)))]; };
    return at(0.98) - at(0.02);
}

/// Maximum clique by Bron-Kerbosch with pivoting over a few dozen markers; among the
/// largest, the one whose worst pair range is smallest.
struct CliqueSearch {
    const std::vector<std::vector<double>>& range;
    const std::vector<std::vector<bool>>& edge;
    std::vector<int> best;
    double bestSpread = std::numeric_limits<double>::infinity();

    double spreadOf(const std::vector<int>& set) const {
        double s = 0;
        for (size_t i = 0; i < set.size(); ++i)
            for (size_t j = i + 1; j < set.size(); ++j) s = std::max(s, range[set[i]][set[j]]);
        return s;
    }
    void expand(std::vector<int>& clique, std::vector<int> candidates, std::vector<int> excluded) {
        if (candidates.empty() && excluded.empty()) {
            const double s = spreadOf(clique);
            if (clique.size() > best.size() || (clique.size() == best.size() && s < bestSpread)) best = clique, bestSpread = s;
            return;
        }
        if (clique.size() + candidates.size() < best.size()) return;  // cannot beat the best
        int pivot = !candidates.empty() ? candidates.front() : excluded.front();
        for (int v : std::vector<int>(candidates)) {
            if (edge[pivot][v]) continue;
            std::vector<int> nextCandidates, nextExcluded;
            for (int u : candidates)
                if (edge[v][u]) nextCandidates.push_back(u);
            for (int u : excluded)
                if (edge[v][u]) nextExcluded.push_back(u);
            clique.push_back(v);
            expand(clique, nextCandidates, nextExcluded);
            clique.pop_back();
            candidates.erase(std::find(candidates.begin(), candidates.end(), v));
            excluded.push_back(v);
        }
    }
};

}  // namespace

Result<RigidSet> findRigidMarkers(const MarkerSet& capture, const RigidSetOptions& options, const std::string& captureName) {
    std::vector<int> markers = options.candidates;
    if (markers.empty())
        for (int m = 0; m < capture.markerCount(); ++m) markers.push_back(m);
    const int n = static_cast<int>(markers.size());
    std::vector<std::vector<double>> range(n, std::vector<double>(n, 0.0));
    std::vector<std::vector<bool>> edge(n, std::vector<bool>(n, false));
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j) {
            range[i][j] = range[j][i] = distanceRange(capture, markers[i], markers[j], options.minFramesTogether);
            edge[i][j] = edge[j][i] = range[i][j] <= options.tolerance;
        }
    CliqueSearch search{range, edge, {}, std::numeric_limits<double>::infinity()};
    std::vector<int> clique, all(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) all[i] = i;
    search.expand(clique, all, {});
    if (search.best.size() < 3) {
        double tightest = std::numeric_limits<double>::infinity();  // of any three markers
        for (int i = 0; i < n; ++i)
            for (int j = i + 1; j < n; ++j)
                for (int k = j + 1; k < n; ++k) tightest = std::min(tightest, std::max({range[i][j], range[i][k], range[j][k]}));
        char text[160];
        std::snprintf(text, sizeof text, ": no three markers keep their distances within %g over the take (the most rigid three vary by %g)", options.tolerance,
                      tightest);
        return makeOptionError(ErrorCode::InvalidInput, "stabilize",
                               captureName + text + "; name the markers that move with the skull, or turn stabilisation off");
    }
    // A member much less rigid than the rest (a marker that moves a little, just within
    // tolerance) tilts every pose it takes part in: drop such members while more than
    // four remain. "Much less": its median range to the others over twice the members'
    // typical median range.
    std::vector<int> members = search.best;
    while (members.size() > 4) {
        std::vector<double> typical;
        for (int i : members) {
            std::vector<double> r;
            for (int j : members)
                if (j != i) r.push_back(range[i][j]);
            std::nth_element(r.begin(), r.begin() + r.size() / 2, r.end());
            typical.push_back(r[r.size() / 2]);
        }
        std::vector<double> sorted = typical;
        std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
        const double median = sorted[sorted.size() / 2];
        const size_t loosest = static_cast<size_t>(std::max_element(typical.begin(), typical.end()) - typical.begin());
        if (typical[loosest] <= 2.0 * median + 0.05 * options.tolerance) break;
        members.erase(members.begin() + static_cast<std::ptrdiff_t>(loosest));
    }
    RigidSet set;
    for (int i : members) set.markers.push_back(markers[i]);
    std::sort(set.markers.begin(), set.markers.end());
    set.spread = search.spreadOf(members);
    return set;
}

bool HeadMotion::moves() const { return rigidMax > kHeadMotionOverResidual * residualMedian; }

HeadMotion measureHeadMotion(const MarkerSet& capture, const std::vector<int>& markers, int reference) {
    HeadMotion motion;
    if (reference < 0 || reference >= capture.frameCount()) return motion;
    std::vector<double> left;
    std::vector<int> seen;
    for (int k = 0; k < capture.frameCount(); ++k) {
        seen.clear();
        for (int m : markers)
            if (!capture.missing(k, m) && !capture.missing(reference, m)) seen.push_back(m);
        if (seen.size() < 3) continue;
        Eigen::MatrixX3d from(seen.size(), 3), to(seen.size(), 3);
        for (size_t i = 0; i < seen.size(); ++i)
            from.row(i) = capture.positions.block<1, 3>(reference, 3 * seen[i]), to.row(i) = capture.positions.block<1, 3>(k, 3 * seen[i]);
        auto fit = kabsch(from, to);
        if (!fit) continue;  // degenerate (collinear) in this frame
        double rigid = 0, rest = 0;
        for (Eigen::Index i = 0; i < from.rows(); ++i) {
            const Eigen::RowVector3d placed = fit->apply(from.row(i));
            rigid += (placed - from.row(i)).squaredNorm(), rest += (to.row(i) - placed).squaredNorm();
        }
        motion.rigidMax = std::max(motion.rigidMax, std::sqrt(rigid / from.rows()));
        left.push_back(std::sqrt(rest / from.rows()));
    }
    motion.frames = static_cast<int>(left.size());
    if (!left.empty()) {
        const auto at = left.begin() + static_cast<long>(left.size() / 2);
        std::nth_element(left.begin(), at, left.end());
        motion.residualMedian = *at;
    }
    return motion;
}

}  // namespace fd
