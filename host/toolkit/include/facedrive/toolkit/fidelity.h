#pragma once
/// \file fidelity.h
/// How far a predicted animation is from dense ground truth (shared/data README):
/// unexplained motion sqrt(sum |pred - truth|^2 / sum |truth - rest|^2), 0 perfect,
/// 1 no better than the rest pose, plus per-vertex error statistics.

#include <vector>

#include <string>

#include <facedrive/core/result.h>
#include <facedrive/io/point_cache.h>
#include <facedrive/io/weight_tracks.h>

namespace fd::toolkit {

/// Error figures over one vertex subset, all frames.
struct ErrorFigures {
    double unexplainedMotion = 0.0;
    double meanError = 0.0;  ///< mean over (vertex, frame) of |pred - truth|, rig units
    double p95Error = 0.0;
    double maxError = 0.0;
    int vertices = 0;
};

/// Figures over all vertices and over those that move more than `movingThreshold` in
/// some frame of the truth.
struct FidelityReport {
    ErrorFigures all, moving;
    std::vector<double> vertexRms;  ///< #V root-mean-square error over frames
};

/// Compares per-frame predicted positions with the truth cache, frame by frame, against
/// the rest positions (#V x 3 each, packed). Frame and vertex counts must agree.
FidelityReport compareWithTruth(const std::vector<std::vector<float>>& predicted, const PointCache& truth, const std::vector<float>& rest,
                                double movingThreshold);

/// How far solved blendshape weights are from recorded ones.
struct WeightFigures {
    double rms = 0.0;                                      ///< over every (frame, shape) of the truth's shapes
    double unexplained = 0.0;                              ///< sqrt(sum (w - truth)^2 / sum truth^2): 0 perfect, 1 no better than all zero
    std::vector<std::pair<std::string, double>> perShape;  ///< RMS per shape, worst first
    int shapes = 0, frames = 0;
};

/// Compares `solved` (frames x K, in `names`' order) with `truth`, shape by shape by name
/// (the truth's shapes the basis lacks are errors), frame by frame: by index where the
/// counts agree, else at each frame's time (frame / rateHz) interpolated in the truth.
Result<WeightFigures> compareWeights(const std::vector<std::vector<float>>& solved, const std::vector<std::string>& names, const WeightTrack& truth,
                                     double rateHz, const std::string& truthName);

}  // namespace fd::toolkit
