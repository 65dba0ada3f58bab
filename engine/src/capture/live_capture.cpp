#include <facedrive/capture/live_capture.h>

#include <algorithm>

#include <facedrive/core/missing_samples.h>

namespace fd {

namespace {

/// The columns' distances along the rig's skin: its features come first, in its order.
Eigen::MatrixXd columnSkinDistances(const RigRuntime& rig, const std::vector<std::string>& columns) {
    std::vector<std::string> labels = columns;
    for (int i = 0; i < rig.featureCount() && i < static_cast<int>(labels.size()); ++i) labels[i] = rig.features[i].name;
    return skinDistances(rig, labels);
}

}  // namespace

LiveCapture::LiveCapture(const RigRuntime& rig, LiveCaptureOptions options)
    : m_rig(rig), m_options(std::move(options)),
      m_cleaner(static_cast<int>(m_options.columns.size()), forFrameRate(m_options.clean, m_options.rateHz), m_options.mmPerUnit,
                m_options.neutral ? &*m_options.neutral : nullptr, columnSkinDistances(rig, m_options.columns)) {
    const int columns = static_cast<int>(m_options.columns.size());
    for (int i = 0; i < columns; ++i) m_column.emplace(m_options.columns[i], i);
    m_markers.resize(columns, 3);
    m_last = FrameMarkers::Constant(columns, 3, kMissing);  // NaN: never seen
    m_lastSeen.assign(columns, 0);
    if (m_options.oneEuro) m_filter.emplace(columns, *m_options.oneEuro);
}

Result<bool> LiveCapture::apply(const MarkerFrame& frame, Eigen::MatrixX3d& target) {
    m_markers.setConstant(kMissing);
    for (const LabelledMarker& m : frame.markers) {
        const auto it = m_column.find(m.label);
        if (it == m_column.end()) {
            ++m_unknownLabels;
            continue;
        }
        m_markers.row(it->second) << m.x, m.y, m.z;
        m_markers.row(it->second) *= m_options.unitScale;  // into the rig's units
    }
    m_cleaner.apply(m_markers, frame.number);
    // Hold each lost marker at its last position for up to maxGapFrames frames.
    for (Eigen::Index i = 0; i < m_markers.rows(); ++i) {
        if (!m_markers.row(i).hasNaN()) {
            m_last.row(i) = m_markers.row(i);
            m_lastSeen[i] = frame.number;
        } else if (!m_last.row(i).hasNaN() && static_cast<int64_t>(frame.number) - m_lastSeen[i] <= m_options.maxGapFrames) {
            m_markers.row(i) = m_last.row(i);
            ++m_held;
        }
    }
    if (m_filter) {
        const int32_t steps = m_lastNumber ? std::max<int32_t>(1, frame.number - *m_lastNumber) : 1;
        m_filter->apply(m_markers, steps / m_options.rateHz);
    }
    m_lastNumber = frame.number;
    if (!m_stream) {
        const FrameMarkers* neutral = m_options.neutral ? &*m_options.neutral : nullptr;
        if (!neutral && m_markers.hasNaN()) return false;  // wait for a complete frame
        auto stream =
            CaptureStream::create(m_rig, neutral ? *neutral : m_markers, m_options.stabilizers, m_options.retarget,
                                  neutral ? "the neutral capture's frame" : "the neutral frame (" + std::to_string(frame.number) + ", the first complete one)");
        if (!stream) return stream.error();
        m_stream = std::move(*stream);
    }
    if (auto applied = m_stream->apply(m_markers, target, m_scratch); !applied)
        return prefixed(applied.error(), "frame " + std::to_string(frame.number) + ": ");
    m_heldPoses += m_scratch.heldPose;
    return true;
}

}  // namespace fd
