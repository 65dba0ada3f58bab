#include <facedrive/toolkit/fidelity.h>

#include <algorithm>
#include <cassert>
#include <cmath>

namespace fd::toolkit {
namespace {

ErrorFigures figures(const std::vector<std::vector<float>>& predicted, const PointCache& truth, const std::vector<float>& rest,
                     const std::vector<bool>& include) {
    ErrorFigures f;
    double errorSq = 0.0, motionSq = 0.0, sum = 0.0;
    std::vector<double> errors;
    for (size_t k = 0; k < predicted.size(); ++k)
        for (size_t v = 0; v < include.size(); ++v) {
            if (!include[v]) continue;
            double e2 = 0.0, m2 = 0.0;
            for (int c = 0; c < 3; ++c) {
                const double t = truth.samples[k][3 * v + c];
                e2 += std::pow(predicted[k][3 * v + c] - t, 2);
                m2 += std::pow(t - rest[3 * v + c], 2);
            }
            errorSq += e2, motionSq += m2;
            errors.push_back(std::sqrt(e2));
            sum += errors.back();
        }
    f.vertices = static_cast<int>(std::count(include.begin(), include.end(), true));
    if (errors.empty()) return f;
    f.unexplainedMotion = motionSq > 0 ? std::sqrt(errorSq / motionSq) : 0.0;
    f.meanError = sum / static_cast<double>(errors.size());
    auto p95 = errors.begin() + static_cast<long>(0.95 * static_cast<double>(errors.size() - 1));
    std::nth_element(errors.begin(), p95, errors.end());
    f.p95Error = *p95;
    f.maxError = *std::max_element(errors.begin(), errors.end());
    return f;
}

}  // namespace

FidelityReport compareWithTruth(const std::vector<std::vector<float>>& predicted, const PointCache& truth, const std::vector<float>& rest,
                                double movingThreshold) {
    assert(predicted.size() == truth.samples.size());
    const size_t nv = rest.size() / 3;
    std::vector<bool> all(nv, true), moving(nv, false);
    FidelityReport report;
    report.vertexRms.assign(nv, 0.0);
    for (size_t k = 0; k < truth.samples.size(); ++k)
        for (size_t v = 0; v < nv; ++v) {
            double m2 = 0.0, e2 = 0.0;
            for (int c = 0; c < 3; ++c) {
                m2 += std::pow(truth.samples[k][3 * v + c] - rest[3 * v + c], 2);
                e2 += std::pow(truth.samples[k][3 * v + c] - predicted[k][3 * v + c], 2);
            }
            if (std::sqrt(m2) > movingThreshold) moving[v] = true;
            report.vertexRms[v] += e2;
        }
    for (double& r : report.vertexRms) r = std::sqrt(r / static_cast<double>(std::max<size_t>(1, truth.samples.size())));
    report.all = figures(predicted, truth, rest, all);
    report.moving = figures(predicted, truth, rest, moving);
    return report;
}

Result<WeightFigures> compareWeights(const std::vector<std::vector<float>>& solved, const std::vector<std::string>& names, const WeightTrack& truth,
                                     double rateHz, const std::string& truthName) {
    WeightFigures f;
    const Eigen::Index frames = static_cast<Eigen::Index>(solved.size()), keys = truth.weights.rows();
    if (frames == 0 || keys == 0) return makeError(ErrorCode::InvalidInput, truthName + ": no frames to compare");
    const bool byIndex = frames == keys;
    if (!byIndex && (truth.times.empty() || !(rateHz > 0)))
        return makeError(ErrorCode::InvalidInput, truthName + ": " + std::to_string(keys) + " frames of weights for " + std::to_string(frames) +
                                                      " frames, and no times to match them by");
    std::vector<int> column;
    for (const std::string& name : truth.names) {
        const auto at = std::find(names.begin(), names.end(), name);
        if (at == names.end()) return makeError(ErrorCode::InvalidInput, truthName + ": shape " + name + " is not in the rig's basis");
        column.push_back(static_cast<int>(at - names.begin()));
    }
    double squared = 0.0, truthSquared = 0.0;
    std::vector<double> perShape(truth.names.size(), 0.0);
    for (Eigen::Index t = 0; t < frames; ++t) {
        Eigen::VectorXd expected(static_cast<Eigen::Index>(truth.names.size()));
        if (byIndex) {
            expected = truth.weights.row(t).transpose();
        } else {  // at the frame's time, between the keys around it
            const double time = truth.times.front() + t / rateHz;
            const auto after = std::lower_bound(truth.times.begin(), truth.times.end(), time);
            const Eigen::Index b = std::min<Eigen::Index>(after - truth.times.begin(), keys - 1), a = std::max<Eigen::Index>(b - 1, 0);
            const double span = truth.times[b] - truth.times[a], u = span > 0 ? std::clamp((time - truth.times[a]) / span, 0.0, 1.0) : 0.0;
            expected = ((1 - u) * truth.weights.row(a) + u * truth.weights.row(b)).transpose();
        }
        for (size_t k = 0; k < column.size(); ++k) {
            const double d = solved[t][column[k]] - expected[static_cast<Eigen::Index>(k)];
            perShape[k] += d * d, squared += d * d, truthSquared += expected[static_cast<Eigen::Index>(k)] * expected[static_cast<Eigen::Index>(k)];
        }
    }
    f.frames = static_cast<int>(frames);
    f.shapes = static_cast<int>(column.size());
    f.rms = std::sqrt(squared / (static_cast<double>(frames) * column.size()));
    f.unexplained = truthSquared > 0 ? std::sqrt(squared / truthSquared) : 0.0;
    for (size_t k = 0; k < column.size(); ++k) f.perShape.emplace_back(truth.names[k], std::sqrt(perShape[k] / frames));
    std::sort(f.perShape.begin(), f.perShape.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
    return f;
}

}  // namespace fd::toolkit
