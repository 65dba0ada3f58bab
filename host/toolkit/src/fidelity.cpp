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

}  // namespace fd::toolkit
