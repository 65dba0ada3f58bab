#pragma once
/// \file live_marker_cleaner.h
/// The causal cleaner of a live stream: each frame decided when it arrives, from the
/// frames before it, with the same tests as the whole-take cleaner
/// (facedrive/capture/marker_cleaning.h) where causality allows (docs/CLEANING.md says
/// where they differ). Bounded work per frame; allocates nothing after its neighbours are
/// known.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include <facedrive/capture/marker_cleaning.h>

namespace fd {

/// What the live cleaner did so far.
struct LiveCleaningCounts {
    long rejectedSamples = 0;  ///< jumps and ghosts left out
    long frozenSamples = 0;
    long swaps = 0;            ///< label swaps undone (a swap back counts again)
    long unresolvedJumps = 0;  ///< markers that stayed away for maxFaultFrames and were then taken where they are
    double maxJitterMm = 0.0;  ///< the highest marker's high-frequency RMS so far, mm
};

class LiveMarkerCleaner {
public:
    /// `columns` rows per frame, in units of `mmPerUnit` millimetres. `skin`: the rows'
    /// distances along the skin (skinDistances; NaN for rows on no feature; empty: none), which choose
    /// the neighbours of the rows on the rig's features; the other rows take their nearest
    /// in `reference`, a frame with every row present (none: the first complete frame that
    /// arrives).
    LiveMarkerCleaner(int columns, const CleaningOptions& options, double mmPerUnit, const Eigen::MatrixX3d* reference = nullptr, Eigen::MatrixXd skin = {});

    /// Cleans one frame in place: rows exchanged where labels swapped, rows not believed
    /// set to NaN. Frames before the neighbours are known pass as they are.
    void apply(Eigen::MatrixX3d& markers, int32_t frameNumber);

    LiveCleaningCounts counts() const;
    const CleaningOptions& options() const { return m_options; }

private:
    void findNeighbours(const Eigen::MatrixX3d& reference);
    /// The median displacement of row i's neighbours to `now` from `then`: their rows in
    /// m_snapshot when row i was last believed (`fromSnapshot`), else their rows of `then`.
    Eigen::Vector3d neighbourMotion(int i, const Eigen::MatrixX3d& now, const Eigen::MatrixX3d& then, bool fromSnapshot);

    CleaningOptions m_options;
    double m_mmPerUnit;
    Eigen::MatrixXd m_skin;            // columns x columns, or empty
    double m_jump, m_still, m_travel;  // thresholds in stream units
    int m_columns, m_k;
    bool m_ready = false;
    std::vector<int> m_neighbours;        // m_k per row
    std::vector<int> m_source;            // row i of a cleaned frame is row m_source[i] of what arrives
    Eigen::MatrixX3d m_in, m_rowScratch;  // the frame as it came, and so by label
    Eigen::MatrixX3d m_last, m_previous;  // each row's last believed sample; its last sample
    Eigen::MatrixX3d m_snapshot;          // each row's neighbours when it was last believed
    Eigen::MatrixX3d m_median;            // each row's neighbours' motion this frame
    std::vector<int32_t> m_lastFrame, m_previousFrame;
    std::vector<int> m_rejectRun, m_frozenRun, m_settleRun;
    // Frozen: how far each row has moved with its neighbours so far (its own path and
    // theirs), and their net motion since it last moved.
    std::vector<double> m_ownPath, m_neighbourPath;
    Eigen::MatrixX3d m_missed;
    std::vector<char> m_jumps, m_frozenNow;
    std::vector<double> m_step, m_lastStep;  // each row's step this frame, and into its last believed sample (0: none)
    // Jitter (the mean of third differences, the whole-take cleaner's median): each row's
    // believed samples before its last, and the running sums.
    Eigen::MatrixX3d m_beforeLast, m_thirdLast;
    std::vector<int32_t> m_beforeLastFrame, m_thirdLastFrame;
    std::vector<double> m_jitterSum;
    std::vector<long> m_jitterCount;
    LiveCleaningCounts m_counts;
};

}  // namespace fd
