#pragma once
/// \file marker_set.h
/// Labelled marker trajectories, whatever file they came from.

#include <string>
#include <vector>

#include <Eigen/Core>

namespace fd {

/// frames x markers samples; a missing sample (gap, occlusion) is NaN in all three.
struct MarkerSet {
    std::vector<std::string> labels;
    Eigen::MatrixXd positions;  ///< frames x (3 * markers): x, y, z per marker
    double rateHz = 0.0;        ///< 0 when the file does not say
    int firstFrame = 0;
    std::string units;  ///< "mm", "cm", "m", or empty when the file does not say
    /// The capture's up axis by its format's convention: C3D POINT:Y_SCREEN, else +Z (labs);
    /// TRC and CSV +Y. A hint for aligning without landmarks, not a promise.
    Eigen::Vector3d upAxis = Eigen::Vector3d::UnitY();
    std::vector<std::string> warnings;  ///< what the reader tolerated (e.g. data shorter than declared)

    int frameCount() const { return static_cast<int>(positions.rows()); }
    int markerCount() const { return static_cast<int>(labels.size()); }
    /// Index of the marker labelled `label`, or -1.
    int markerIndex(const std::string& label) const;
    /// True when marker m has no sample at frame k.
    bool missing(int frame, int marker) const;
    /// Number of missing (frame, marker) samples.
    long missingCount() const;
};

}  // namespace fd
