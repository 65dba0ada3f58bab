#pragma once
/// \file missing_samples.h
/// facedrive's one encoding of "this sample is missing": NaN coordinates. A marker the
/// tracker lost, a gap too long to fill, a feature left out of a frame: a row of positions
/// holding NaN. Missing samples are data, not errors; an infinite coordinate is an error.

#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Core>

namespace fd {

inline constexpr double kMissing = std::numeric_limits<double>::quiet_NaN();

/// True when the row holds a NaN (the sample is missing).
template <class Row>
bool isMissing(const Row& row) {
    return row.array().isNaN().any();
}

/// Per row of `positions` (n x 3): true where the row is not missing. For the caches and
/// masks inside the library; its interfaces take the NaN rows themselves.
inline std::vector<bool> presentRows(const Eigen::MatrixX3d& positions) {
    std::vector<bool> present(static_cast<size_t>(positions.rows()));
    for (Eigen::Index i = 0; i < positions.rows(); ++i) present[i] = !isMissing(positions.row(i));
    return present;
}

}  // namespace fd
