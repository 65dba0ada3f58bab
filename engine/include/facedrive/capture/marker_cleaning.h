#pragma once
/// \file marker_cleaning.h
/// Which samples of a capture to believe: spikes, swapped labels, frozen markers and
/// jitter, decided from the take itself (docs/CLEANING.md). Markers on skin move with
/// their neighbours, so every test looks at a marker's motion relative to the median
/// motion of the markers that move with it (along the skin where a rig is known, else
/// those whose motion over the take is nearest its own): the head's motion and the face's
/// expression cancel, a tracker's fault does not. A sample that is not believable becomes missing
/// (gap filling then fills or leaves it out); a swap is undone. This is the whole-take
/// version, which may look ahead; facedrive/capture/live_marker_cleaner.h is the causal one.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <facedrive/capture/marker_set.h>
#include <facedrive/core/result.h>
#include <facedrive/runtime/rig_runtime.h>

namespace fd {

enum class CleaningMode {
    None,    ///< samples used as they come
    Report,  ///< faults found and reported, samples used as they come
    Repair,  ///< faults found, reported and repaired (the default)
};

/// "none", "report" or "repair"; nullopt for anything else.
std::optional<CleaningMode> parseCleaningMode(const std::string& name);
const char* cleaningModeName(CleaningMode mode);

/// The tests' thresholds, in millimetres per capture frame (measured on real takes:
/// docs/CLEANING.md). Field names are the option names errors speak of.
struct CleaningOptions {
    CleaningMode mode = CleaningMode::Repair;
    /// A sample (or up to three in a row) this far from where the frames around it put it is a spike.
    double spikeMm = 2.0;
    /// A step this large between frames starts or ends a fault: a swap, or a marker that
    /// leaves its track and comes back.
    double jumpMm = 5.0;
    /// A fault lasts at most this many frames; a jump with no return within it is reported,
    /// not repaired (facedrive cannot tell which side of it is wrong).
    int maxFaultFrames = 60;
    /// A marker that moves less than frozenMm per frame for frozenFrames frames or more
    /// while it misses frozenMoveMm of where its neighbours say it should have gone, and
    /// catches up when found again, is frozen (live: without waiting for the catch-up).
    double frozenMm = 0.005;
    int frozenFrames = 5;
    double frozenMoveMm = 0.2;
    /// Live, with no catch-up to confirm it, a marker is frozen once it misses this much:
    /// noiseless skin that keeps still while its neighbours move (a synthetic take's) is not.
    double liveFrozenMoveMm = 1.0;
    /// Repair smooths a marker whose jitter (high-frequency RMS) is above this.
    double jitterMm = 0.3;
    int neighbours = 6;  ///< the markers a marker's motion is compared with
};

/// Frames first..last (0-based, inclusive).
struct FrameSpan {
    int first = 0, last = 0;
    int frames() const { return last - first + 1; }
};

/// One marker's findings.
struct MarkerCleaning {
    std::string label;
    std::vector<FrameSpan> rejected;  ///< spikes and faults
    std::vector<FrameSpan> frozen;
    int swaps = 0;          ///< swaps with another marker that were undone
    double jitterMm = 0.0;  ///< high-frequency RMS of its track (the second difference's), mm
    int smoothing = 0;      ///< repair: radius of the moving average it was given (0: none)
    long rejectedSamples() const;
    long frozenSamples() const;
};

/// Two markers' labels exchanged from frame `first` to `last`.
struct MarkerSwap {
    int a = 0, b = 0;  ///< markers
    FrameSpan frames;
};

/// A jump with no return within maxFaultFrames: reported, left as it is.
struct UnresolvedJump {
    int marker = 0, frame = 0;
    double mm = 0.0;
};

struct CleaningReport {
    CleaningMode mode = CleaningMode::None;
    std::vector<MarkerCleaning> markers;  ///< every marker of the capture, in its order
    std::vector<MarkerSwap> swaps;
    std::vector<UnresolvedJump> jumps;
    long rejectedSamples() const;
    long frozenSamples() const;
    double maxJitterMm() const;
    /// "3 spikes or faults (12 samples), 1 swap, 1 frozen span (40 samples), jitter up to
    /// 0.12 mm", or "nothing to clean".
    std::string summary() const;
    /// What a user is told about `captureName`: the summary and the first findings by
    /// marker and frame; empty when there is nothing to tell.
    std::string notice(const std::string& captureName) const;
};

/// Checks the options' values; errors name the field.
Result<void> checkCleaningOptions(const CleaningOptions& options);

/// Distances along `rig`'s skin between the markers `labels` names (labels x labels, the
/// geodesics between their features; NaN for a label that is no feature of the rig).
Eigen::MatrixXd skinDistances(const RigRuntime& rig, const std::vector<std::string>& labels);

/// Finds the faults of `markers` (capture units; `mmPerUnit` converts) and, in Repair
/// mode, repairs them in place: rejected and frozen samples become missing, swaps are
/// undone, jittering markers smoothed. Report mode leaves `markers` as it was. `skin`
/// (skinDistances of its labels), where given, chooses the neighbours of the markers on
/// the rig's features.
CleaningReport cleanMarkers(MarkerSet& markers, const CleaningOptions& options, double mmPerUnit, const Eigen::MatrixXd* skin = nullptr);

/// The rate the thresholds were set at (the real takes of docs/CLEANING.md).
inline constexpr double kCleaningRateHz = 60.0;

/// `options` for a take at `rateHz`: below kCleaningRateHz the face moves further between
/// frames, so the spike and jump thresholds grow in proportion (a 30 Hz take's are
/// twice); at or above it, and for an unknown rate (0), they are as given.
CleaningOptions forFrameRate(CleaningOptions options, double rateHz);

}  // namespace fd
