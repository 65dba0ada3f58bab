#pragma once
/// \file live_capture.h
/// Frames of a live stream to target feature positions, causally (no future frames):
/// labels to columns, units, short gaps held, jitter filtered, the neutral frame taken as
/// it comes, then the capture chain's per-frame part (facedrive/capture/capture_stream.h).
/// A CapturePlan (facedrive/capture/capture_plan.h) makes one from its options.

#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include <facedrive/capture/capture_stream.h>
#include <facedrive/capture/live_marker_cleaner.h>
#include <facedrive/capture/marker_frame.h>
#include <facedrive/capture/one_euro_filter.h>

namespace fd {

struct LiveCaptureOptions {
    /// The stream's columns by the labels the tracker sends (before any label map): the
    /// rig's features in rig order, then the stabilisation markers that are not features.
    std::vector<std::string> columns;
    std::vector<int> stabilizers;  ///< rows of `columns` that stabilise
    double unitScale = 1.0;        ///< capture units -> rig units
    /// A marker lost for up to this many frames keeps its last position; longer, it is
    /// left out (the offline chain interpolates instead: it has the future).
    int maxGapFrames = 10;
    RetargetOptions retarget;
    /// The neutral frame's markers (in `columns`, rig units); none: the first frame
    /// with every column present.
    std::optional<FrameMarkers> neutral;
    /// Jitter filter on the markers (after holding, before stabilisation); none: off.
    std::optional<OneEuroParameters> oneEuro;
    double rateHz = 60;  ///< the tracker's frame rate: frame numbers to seconds for the filter
    /// Spikes, swaps and frozen markers, causally (before holding and filtering).
    CleaningOptions clean;
    double mmPerUnit = 10.0;  ///< millimetres per rig unit, for the cleaning's thresholds
};

class LiveCapture {
public:
    LiveCapture(const RigRuntime& rig, LiveCaptureOptions options);

    /// The frame's target feature positions (n x 3, NaN rows for features left out) into
    /// `target`; false while no neutral frame has come yet. Markers with labels outside the
    /// columns are counted in unknownLabels(). From the second frame on it allocates nothing.
    Result<bool> apply(const MarkerFrame& frame, Eigen::MatrixX3d& target);

    long unknownLabels() const { return m_unknownLabels; }
    long heldSamples() const { return m_held; }
    /// Frames with fewer than 3 stabilisation markers, or degenerate ones, that kept the
    /// last frame's head pose.
    long heldPoseFrames() const { return m_heldPoses; }
    LiveCleaningCounts cleaning() const { return m_cleaner.counts(); }
    const LiveCaptureOptions& options() const { return m_options; }

private:
    const RigRuntime& m_rig;
    LiveCaptureOptions m_options;
    std::unordered_map<std::string, int> m_column;
    std::optional<CaptureStream> m_stream;
    LiveMarkerCleaner m_cleaner;
    std::optional<OneEuroFilter> m_filter;
    std::optional<int32_t> m_lastNumber;  // the previous frame's, for the filter's time step
    FrameMarkers m_markers, m_last;       // this frame's and each column's last seen
    CaptureStream::Scratch m_scratch;
    std::vector<int32_t> m_lastSeen;  // frame number of m_last's rows
    long m_unknownLabels = 0, m_held = 0, m_heldPoses = 0;
};

}  // namespace fd
