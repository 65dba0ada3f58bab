#pragma once
/// \file one_euro_filter.h
/// The One-Euro filter (Casiez, Roussel, Vogel, "1 Euro Filter: A Simple Speed-based
/// Low-pass Filter for Noisy Input in Interactive Systems", CHI 2012) on marker
/// positions: a first-order low-pass whose cutoff rises with the speed, so that a still
/// marker stops jittering and a fast one does not lag. Causal: for live input.

#include <Eigen/Core>

namespace fd {

struct OneEuroParameters {
    double minCutoffHz = 1.0;         ///< the cutoff at rest: lower, less jitter
    double beta = 0.0;                ///< how fast the cutoff rises with speed (per unit/s): higher, less lag
    double derivativeCutoffHz = 1.0;  ///< the cutoff of the speed estimate
};

/// Filters rows of 3D samples (one row per marker) frame after frame. A NaN row (a lost
/// marker) passes through and leaves that marker's state as it was.
class OneEuroFilter {
public:
    OneEuroFilter(int rows, OneEuroParameters parameters);

    /// Filters `samples` in place; `dtSeconds` since the previous call (> 0).
    void apply(Eigen::MatrixX3d& samples, double dtSeconds);

private:
    OneEuroParameters m_parameters;
    Eigen::MatrixX3d m_value, m_speed;  // the filtered position and speed per row
    Eigen::Array<bool, Eigen::Dynamic, 1> m_started;
};

}  // namespace fd
