#pragma once
/// \file fidelity.h
/// How far a predicted animation is from dense ground truth (shared/data README):
/// unexplained motion sqrt(sum |pred - truth|^2 / sum |truth - rest|^2), 0 perfect,
/// 1 no better than the rest pose, plus per-vertex error statistics.

#include <vector>

#include <facedrive/io/point_cache.h>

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

}  // namespace fd::toolkit
