#pragma once
/// \file neighbour_motion.h
/// The motion a marker's neighbours agree on: the coordinate-wise median of their
/// displacements, robust to one or two of them being wrong. The offline and the live
/// cleaner compare each marker's own displacement with it.

#include <algorithm>
#include <array>

#include <Eigen/Core>

namespace fd::cleaning {

/// The most neighbours a marker is compared with (CleaningOptions::neighbours is clamped to it).
constexpr int kMaxNeighbours = 16;

/// A tracker's fault stands out from the motion around it: a jump is also this many times
/// larger than the marker's steps (relative to its neighbours) just before it (and, over a
/// whole take, just after it), as a spike is than the steps around it. A genuine motion,
/// however fast, takes more than one frame.
constexpr double kFaultOverMotion = 4.0;

/// Displacements gathered without allocating; median() of what was added.
class NeighbourMotion {
public:
    void clear() { m_count = 0; }
    void add(const Eigen::Vector3d& displacement) {
        if (m_count < kMaxNeighbours) m_values[m_count++] = displacement;
    }
    int count() const { return m_count; }
    /// Coordinate-wise median (zero when nothing was added: no neighbour says anything).
    Eigen::Vector3d median() {
        Eigen::Vector3d out = Eigen::Vector3d::Zero();
        if (m_count == 0) return out;
        std::array<double, kMaxNeighbours> axis;
        for (int c = 0; c < 3; ++c) {
            for (int i = 0; i < m_count; ++i) axis[i] = m_values[i][c];
            const int mid = m_count / 2;
            std::nth_element(axis.begin(), axis.begin() + mid, axis.begin() + m_count);
            double value = axis[mid];
            if (m_count % 2 == 0) value = 0.5 * (value + *std::max_element(axis.begin(), axis.begin() + mid));
            out[c] = value;
        }
        return out;
    }

private:
    std::array<Eigen::Vector3d, kMaxNeighbours> m_values;
    int m_count = 0;
};

}  // namespace fd::cleaning
