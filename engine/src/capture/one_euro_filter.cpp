#include <facedrive/capture/one_euro_filter.h>

#include <cmath>

namespace fd {
namespace {

/// The smoothing factor of a first-order low-pass at `cutoffHz` over `dt` seconds.
double smoothing(double cutoffHz, double dt) {
    const double tau = 1.0 / (2.0 * M_PI * cutoffHz);
    return 1.0 / (1.0 + tau / dt);
}

}  // namespace

OneEuroFilter::OneEuroFilter(int rows, OneEuroParameters parameters)
    : m_parameters(parameters), m_value(Eigen::MatrixX3d::Zero(rows, 3)), m_speed(Eigen::MatrixX3d::Zero(rows, 3)),
      m_started(Eigen::Array<bool, Eigen::Dynamic, 1>::Constant(rows, false)) {}

void OneEuroFilter::apply(Eigen::MatrixX3d& samples, double dt) {
    const double derivativeAlpha = smoothing(m_parameters.derivativeCutoffHz, dt);
    for (Eigen::Index i = 0; i < samples.rows(); ++i) {
        if (samples.row(i).hasNaN()) continue;
        if (!m_started(i)) {
            m_value.row(i) = samples.row(i);
            m_speed.row(i).setZero();
            m_started(i) = true;
            continue;
        }
        // Speed first (itself low-passed), then the position's cutoff from its magnitude.
        const Eigen::RowVector3d speed = (samples.row(i) - m_value.row(i)) / dt;
        m_speed.row(i) += derivativeAlpha * (speed - m_speed.row(i));
        const double alpha = smoothing(m_parameters.minCutoffHz + m_parameters.beta * m_speed.row(i).norm(), dt);
        m_value.row(i) += alpha * (samples.row(i) - m_value.row(i));
        samples.row(i) = m_value.row(i);
    }
}

}  // namespace fd
