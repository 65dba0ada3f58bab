#pragma once
/// \file weight_tracks.h
/// Blendshape weights over a take: written as CSV (`frame,time_s,<shape>,...`, one row
/// per frame, the shapes in their basis's order and names; docs/CLI.md, file formats), and
/// read from such a CSV or from a glTF file's animation of its morph targets.

#include <string>
#include <vector>

#include <Eigen/Core>

#include <facedrive/core/result.h>

namespace fd {

/// The CSV text; time_s is frame / rateHz (empty where the rate is unknown, 0).
std::string formatWeightsCsv(const std::vector<std::string>& names, const std::vector<std::vector<float>>& weights, double rateHz);

/// formatWeightsCsv written atomically (nothing at `path` on an error).
Result<void> writeWeightsCsv(const std::string& path, const std::vector<std::string>& names, const std::vector<std::vector<float>>& weights, double rateHz);

/// A recorded track of weights.
struct WeightTrack {
    std::vector<std::string> names;  ///< K shapes
    std::vector<double> times;       ///< seconds per frame (a CSV without time_s: empty)
    Eigen::MatrixXd weights;         ///< frames x K
};

/// The weights of a CSV as formatWeightsCsv writes it, or of a glTF file's first
/// animation of its morph targets (named as the file names its targets). Errors name the
/// file, the line or the problem.
Result<WeightTrack> readWeightTrack(const std::string& path);

}  // namespace fd
