#include <facedrive/capture/live_marker_cleaner.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include <facedrive/core/missing_samples.h>
#include "marker_neighbours.h"
#include "neighbour_motion.h"

namespace fd {
namespace {

/// A marker that left its track and is then consistent with itself for this many frames
/// (and sits on no other marker) is taken where it is: the track it left was the wrong one
/// (a slide the whole-take cleaner would have seen coming).
constexpr int kSettleFrames = 3;

bool missingRow(const Eigen::MatrixX3d& m, int i) { return std::isnan(m(i, 0)); }

/// Was frame `earlier` `steps` frames before `frame`? (Frame numbers come off the network:
/// any int32, so the difference is taken in 64 bits.)
bool before(int32_t earlier, int32_t frame, int steps) { return static_cast<int64_t>(frame) - earlier == steps; }

}  // namespace

LiveMarkerCleaner::LiveMarkerCleaner(int columns, const CleaningOptions& options, double mmPerUnit, const Eigen::MatrixX3d* reference, Eigen::MatrixXd skin)
    : m_options(options), m_mmPerUnit(mmPerUnit), m_columns(columns) {
    if (skin.rows() == columns && skin.cols() == columns) m_skin = std::move(skin);
    m_jump = options.jumpMm / mmPerUnit;
    m_still = options.frozenMm / mmPerUnit;
    m_travel = std::max(options.frozenMoveMm, options.liveFrozenMoveMm) / mmPerUnit;
    m_k = std::max(0, std::min({options.neighbours, cleaning::kMaxNeighbours, columns - 1}));
    m_neighbours.assign(static_cast<size_t>(columns) * m_k, 0);
    m_source.resize(columns);
    std::iota(m_source.begin(), m_source.end(), 0);
    const auto nan = [&](Eigen::MatrixX3d& m, int rows) { m = Eigen::MatrixX3d::Constant(rows, 3, kMissing); };
    nan(m_in, columns), nan(m_last, columns), nan(m_previous, columns), nan(m_median, columns), nan(m_beforeLast, columns), nan(m_thirdLast, columns),
        nan(m_rowScratch, columns);
    nan(m_snapshot, columns * m_k);
    m_lastFrame.assign(columns, 0), m_previousFrame.assign(columns, 0), m_beforeLastFrame.assign(columns, 0), m_thirdLastFrame.assign(columns, 0);
    m_rejectRun.assign(columns, 0), m_frozenRun.assign(columns, 0), m_settleRun.assign(columns, 0);
    m_ownPath.assign(columns, 0.0), m_neighbourPath.assign(columns, 0.0), m_jitterSum.assign(columns, 0.0);
    m_missed = Eigen::MatrixX3d::Zero(columns, 3);
    m_jumps.assign(columns, 0), m_frozenNow.assign(columns, 0);
    m_step.assign(columns, 0.0), m_lastStep.assign(columns, 0.0);
    m_jitterCount.assign(columns, 0);
    if (reference && reference->rows() == columns && !reference->hasNaN()) findNeighbours(*reference);
}

void LiveMarkerCleaner::findNeighbours(const Eigen::MatrixX3d& reference) {
    Eigen::MatrixXd distance(m_columns, m_columns);
    for (int i = 0; i < m_columns; ++i)
        for (int j = 0; j < m_columns; ++j) distance(i, j) = (reference.row(i) - reference.row(j)).norm();
    const auto chosen = cleaning::chooseNeighbours(distance, m_skin.size() ? &m_skin : nullptr, m_k);
    for (int i = 0; i < m_columns; ++i)
        for (int j = 0; j < m_k; ++j) m_neighbours[static_cast<size_t>(i) * m_k + j] = chosen[i][j];
    m_ready = true;
}

Eigen::Vector3d LiveMarkerCleaner::neighbourMotion(int i, const Eigen::MatrixX3d& now, const Eigen::MatrixX3d& then, bool fromSnapshot) {
    cleaning::NeighbourMotion motion;
    for (int j = 0; j < m_k; ++j) {
        const int n = m_neighbours[static_cast<size_t>(i) * m_k + j];
        const int row = fromSnapshot ? i * m_k + j : n;
        if (!missingRow(now, n) && !missingRow(then, row)) motion.add((now.row(n) - then.row(row)).transpose());
    }
    return motion.median();
}

void LiveMarkerCleaner::apply(Eigen::MatrixX3d& markers, int32_t frame) {
    if (m_options.mode == CleaningMode::None || markers.rows() != m_columns) return;
    if (!m_ready) {
        if (markers.hasNaN()) return;
        findNeighbours(markers);
    }
    const bool repair = m_options.mode == CleaningMode::Repair;
    // Labels swapped earlier stay swapped until they swap back.
    m_in = markers;
    for (int i = 0; i < m_columns; ++i) markers.row(i) = m_in.row(m_source[i]);
    m_rowScratch = markers;  // this frame as it came, rows by label

    // A row that stays put while its neighbours travel, as far as it has gone with them so
    // far (the whole-take rule without its look-ahead), is frozen: still skin that hardly
    // follows its neighbours (a forehead beside the brows) is not. Live, it cannot wait to
    // see whether the neighbours come back to where it stayed.
    for (int i = 0; i < m_columns; ++i) {
        m_frozenNow[i] = 0;
        if (missingRow(markers, i) || missingRow(m_previous, i) || !before(m_previousFrame[i], frame, 1)) {
            m_frozenRun[i] = 0, m_missed.row(i).setZero();
            continue;
        }
        const Eigen::Vector3d theirs = neighbourMotion(i, m_rowScratch, m_previous, false);
        const double own = (markers.row(i) - m_previous.row(i)).norm();
        m_ownPath[i] += own, m_neighbourPath[i] += theirs.norm();
        const double follows = m_neighbourPath[i] > 0 ? std::min(1.0, m_ownPath[i] / m_neighbourPath[i]) : 1.0;
        if (own > m_still) {
            m_frozenRun[i] = 0, m_missed.row(i).setZero();
            continue;
        }
        ++m_frozenRun[i];
        m_missed.row(i) += theirs.transpose();
        m_frozenNow[i] = m_frozenRun[i] >= m_options.frozenFrames && follows * m_missed.row(i).norm() >= m_travel;
        m_counts.frozenSamples += m_frozenNow[i];
    }
    // Each row's step from its last believed sample, less its neighbours': a jump where it
    // is larger than the threshold and than kFaultOverMotion times the step before it.
    for (int i = 0; i < m_columns; ++i) {
        m_jumps[i] = 0, m_step[i] = 0.0;
        if (m_frozenNow[i] || missingRow(markers, i) || missingRow(m_last, i) || static_cast<int64_t>(frame) - m_lastFrame[i] > m_options.maxFaultFrames)
            continue;
        m_median.row(i) = neighbourMotion(i, markers, m_snapshot, true).transpose();
        const double step = (markers.row(i) - m_last.row(i) - m_median.row(i)).norm();
        m_jumps[i] = step > m_jump && step > cleaning::kFaultOverMotion * m_lastStep[i];
        m_step[i] = before(m_lastFrame[i], frame, 1) ? step : 0.0;
    }
    // Two rows that jump, and would not with their samples exchanged, swapped labels.
    for (int a = 0; a < m_columns; ++a) {
        if (!m_jumps[a]) continue;
        int best = -1;
        double bestCost = INFINITY;
        for (int b = a + 1; b < m_columns; ++b) {
            if (!m_jumps[b]) continue;
            const double sa = (markers.row(b) - m_last.row(a) - m_median.row(a)).norm(), sb = (markers.row(a) - m_last.row(b) - m_median.row(b)).norm();
            if (sa < m_jump && sb < m_jump && sa + sb < bestCost) best = b, bestCost = sa + sb;
        }
        if (best < 0) continue;
        ++m_counts.swaps;
        m_jumps[a] = m_jumps[best] = 0;
        if (!repair) continue;
        markers.row(a).swap(markers.row(best));
        m_rowScratch.row(a).swap(m_rowScratch.row(best));
        std::swap(m_source[a], m_source[best]);
        for (int row : {a, best})  // their steps with the labels put right
            if (m_step[row] > 0) m_step[row] = (markers.row(row) - m_last.row(row) - m_median.row(row)).norm();
    }
    // A row still jumping is left out, unless it has settled on a track of its own.
    for (int i = 0; i < m_columns; ++i) {
        if (!m_jumps[i]) {
            m_settleRun[i] = 0;
            continue;
        }
        bool ghost = false;  // on another marker: the tracker gave it that marker's label
        for (int j = 0; j < m_columns && !ghost; ++j) ghost = j != i && !missingRow(markers, j) && (markers.row(i) - m_rowScratch.row(j)).norm() < 0.5 * m_jump;
        const bool consistent = before(m_previousFrame[i], frame, 1) && !missingRow(m_previous, i) &&
                                (markers.row(i) - m_previous.row(i) - neighbourMotion(i, markers, m_previous, false).transpose()).norm() <= m_jump;
        m_settleRun[i] = !ghost && consistent ? m_settleRun[i] + 1 : 0;
        if (++m_rejectRun[i] > m_options.maxFaultFrames || m_settleRun[i] >= kSettleFrames) {
            ++m_counts.unresolvedJumps;
            m_rejectRun[i] = m_settleRun[i] = 0;
            continue;
        }
        ++m_counts.rejectedSamples;
        if (repair) markers.row(i).setConstant(kMissing);
    }
    // What is believed becomes each row's reference.
    for (int i = 0; i < m_columns; ++i) {
        if (repair && m_frozenNow[i]) markers.row(i).setConstant(kMissing);
        if (!missingRow(m_rowScratch, i)) m_previous.row(i) = m_rowScratch.row(i), m_previousFrame[i] = frame;
        if (missingRow(markers, i)) continue;
        if (before(m_lastFrame[i], frame, 1) && before(m_beforeLastFrame[i], frame, 2) && before(m_thirdLastFrame[i], frame, 3) &&
            !missingRow(m_thirdLast, i)) {
            m_jitterSum[i] += (markers.row(i) - 3.0 * m_last.row(i) + 3.0 * m_beforeLast.row(i) - m_thirdLast.row(i)).squaredNorm();
            ++m_jitterCount[i];
        }
        m_thirdLast.row(i) = m_beforeLast.row(i), m_thirdLastFrame[i] = m_beforeLastFrame[i];
        m_beforeLast.row(i) = m_last.row(i), m_beforeLastFrame[i] = m_lastFrame[i];
        m_lastStep[i] = m_step[i];
        m_last.row(i) = markers.row(i), m_lastFrame[i] = frame;
        m_rejectRun[i] = 0;
        for (int j = 0; j < m_k; ++j) m_snapshot.row(i * m_k + j) = markers.row(m_neighbours[static_cast<size_t>(i) * m_k + j]);
    }
}

LiveCleaningCounts LiveMarkerCleaner::counts() const {
    LiveCleaningCounts c = m_counts;
    for (int i = 0; i < m_columns; ++i)
        if (m_jitterCount[i] > 0) c.maxJitterMm = std::max(c.maxJitterMm, std::sqrt(m_jitterSum[i] / m_jitterCount[i] / 20.0) * m_mmPerUnit);
    return c;
}

}  // namespace fd
