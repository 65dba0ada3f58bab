#pragma once
/// \file capture_plan.h
/// A capture, end to end, as the library runs it: label map, units, neutral frame,
/// smoothing, gaps, stabilisation, retargeting, guard rails and the per-frame solve, for a
/// whole take (a file, a MarkerSet) or for frames as they arrive (a live stream). The
/// command line, Python and an embedder whose markers come from a tracker all run this.
/// Errors about an option's value name it in Error::option by its field name below.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <facedrive/capture/blend_strength.h>
#include <facedrive/capture/capture_to_features.h>
#include <facedrive/capture/live_capture.h>
#include <facedrive/capture/marker_cleaning.h>
#include <facedrive/capture/marker_set.h>
#include <facedrive/capture/plausibility.h>
#include <facedrive/core/result.h>
#include <facedrive/runtime/frame_solver.h>
#include <facedrive/runtime/rig_file_contents.h>
#include <facedrive/runtime/rig_runtime.h>

namespace fd {

/// Which capture markers move with the skull (option `stabilize`).
struct StabilizationOptions {
    enum class Mode {
        RigListElseAuto,  ///< the rig file's list; without one, Auto that may find nothing (then off, with a warning)
        Labels,           ///< `labels`
        Auto,             ///< the most rigid set of the take; finding none is an error
        None,             ///< no stabilisation
    };
    Mode mode = Mode::RigListElseAuto;
    std::vector<std::string> labels;      ///< Mode::Labels
    double rigidToleranceMetres = 0.002;  ///< Auto: distances constant within this over the take
};

/// The markers a StabilizationOptions chose in one capture.
struct StabilizationChoice {
    std::vector<int> markers;         ///< capture columns
    std::vector<std::string> labels;  ///< their labels
    std::string how;                  ///< e.g. "the rig's list", "found: distances constant within 0.4 mm over the take"
    std::string warning;              ///< an implicit search that found nothing: why (then no stabilisation)
    /// "A, B, C (how)", escaped for a terminal.
    std::string text() const;
};

/// Chooses the stabilisation markers of `capture` (whose units are `captureUnits`): fails
/// on a label that is not a marker of it, and when an explicit Auto finds no rigid set. By
/// default (RigListElseAuto) none where the chosen markers show no head motion beyond their
/// own (facedrive/capture/rigid_markers.h, HeadMotion), measured from `neutralFrame`.
Result<StabilizationChoice> chooseStabilizers(const StabilizationOptions& options, const std::vector<std::string>& rigList, const MarkerSet& capture,
                                              const std::string& captureName, const std::string& captureUnits, int neutralFrame = 0);

/// The units a capture is read in, and how they were decided.
struct CaptureUnits {
    std::string units;  ///< "mm", "cm" or "m"
    std::string how;    ///< "given", "the file's", "inferred: its markers span 25.3 cm", "the rig's"
};

/// `given` when not empty, else the file's (C3D POINT:UNITS, TRC), else the unit in which
/// the markers of frame `frame` span a human face (facedrive/core/units.h inferFaceUnits),
/// else `fallback`.
CaptureUnits decideCaptureUnits(const std::string& given, const MarkerSet& capture, int frame, const std::string& fallback);

/// Everything about how a capture drives a rig. The field names are the option names
/// errors speak of (Error::option).
struct CapturePlanOptions {
    std::map<std::string, std::string> labelMap;  ///< capture label -> rig feature name
    /// "mm", "cm" or "m"; empty: what the file says (C3D POINT:UNITS, TRC), else what the
    /// markers' spread says (decideCaptureUnits), else the rig's.
    std::string captureUnits;
    int neutralFrame = 0;  ///< the capture frame (0-based) with the neutral face; retargeting trains on it
    /// Spikes, swaps, frozen markers and jitter found, and repaired (facedrive/capture/marker_cleaning.h).
    CleaningOptions clean;
    int smoothFrames = 0;   ///< centred moving average of the markers over 2N+1 frames (0: off; whole takes)
    int maxGapFrames = 10;  ///< gaps up to this long are filled (live: held); longer ones leave the feature out
    StabilizationOptions stabilize;
    RetargetOptions retarget;
    double resampleHz = 0.0;  ///< > 0: the feature frames resampled to this rate (whole takes)
    /// Guard rails, as fractions of the face's size (faceSize): a marker moving further
    /// between frames jumps; a vertex displaced further makes its frame implausible.
    double maxJump = 0.1;
    double maxDisplacement = 0.25;
    bool strict = false;                       ///< jumps and implausible frames are errors, not warnings
    std::optional<OneEuroParameters> oneEuro;  ///< jitter filter of a live stream (off by default)
    double streamRateHz = 60;                  ///< a live stream's frame rate (the filter's time steps)
    FrameSolveOptions solve;                   ///< the method and its blend
    /// blendshapes: the prior's strength (BlendshapeSolveOptions::strength); none: each
    /// take chooses it by cross-validation (facedrive/capture/blend_strength.h), a live
    /// stream takes 1.
    std::optional<double> blendStrength;
    /// The blendshape methods: scale the solve's L2 and L1 terms by the factor the take's
    /// cross-validation chooses (0 for markers that determine the weights exactly); false:
    /// as given.
    bool chooseRegularisers = true;
};

/// A note for the user about the take, and the option that would change it (may be empty).
struct CaptureNotice {
    std::string message;
    std::string option;
};

/// A whole take through a plan.
struct PlannedTake {
    FeatureFrames frames;
    double rateHz = 0.0;        ///< of `frames` (resampleHz, else the capture's; 0: unknown)
    CaptureUnits captureUnits;  ///< the units the capture was read in, and why
    StabilizationChoice stabilization;
    CleaningReport cleaning;                      ///< what cleaning found (and repaired, in Repair mode)
    std::vector<std::string> unmatched;           ///< capture markers that are neither a feature nor a stabiliser
    std::vector<MarkerJump> jumps;                ///< over maxJump (not strict)
    double jumpLimit = 0.0;                       ///< maxJump in rig units
    PlausibilityLimits limits;                    ///< for evaluating the frames (maxDisplacement in rig units, strict)
    std::vector<CaptureNotice> notices;           ///< the reader's warnings, unmatched markers, long gaps, jumps, stabilisation
    FrameSolveOptions solve;                      ///< the solve this take's frames take (the plan's, its blend strength decided)
    std::optional<BlendStrengthChoice> strength;  ///< the blendshape methods: how the strength and the regularisers were cross-validated
};

/// A rig, its file's contents and a CapturePlanOptions: what any capture of this rig goes
/// through. Keeps references to `rig` and `rigFile`, which must outlive it.
class CapturePlan {
public:
    /// Checks the options' own values (units, neutral frame, rates, tolerances) and that the
    /// rig has the tables the method reads.
    static Result<CapturePlan> create(const RigRuntime& rig, const RigFile& rigFile, CapturePlanOptions options);

    /// A whole take: renamed by the label map, cleaned, smoothed, matched to the features, gaps
    /// filled, stabilised, retargeted, checked for jumps, resampled. `captureName` names
    /// it in errors and notices.
    Result<PlannedTake> take(MarkerSet capture, const std::string& captureName) const;
    /// take() of the capture file at `path` (C3D, TRC, CSV), its reader's warnings noticed.
    Result<PlannedTake> takeFile(const std::string& path) const;
    /// The solve a take's `frames` get with `method` (the plan's options otherwise): the
    /// blendshape methods' strength and regularisers as given, or cross-validated on them;
    /// `chosen` (optional) gets how. take() runs it for the plan's method.
    Result<FrameSolveOptions> solveFor(DeformationMethod method, const FeatureFrames& frames, std::optional<BlendStrengthChoice>* chosen = nullptr) const;

    /// A live stream's chain: the columns by the tracker's labels (the label map undone),
    /// units, gaps, the filter. The neutral frame is the first complete frame received, or
    /// frame neutralFrame of `neutralCapture` when given (named `neutralName` in errors).
    Result<LiveCapture> live(const MarkerSet* neutralCapture = nullptr, const std::string& neutralName = "") const;

    /// The per-frame solve of the plan's method, for a live stream (blend strength: as
    /// given, else 1).
    FrameSolver solver() const;
    /// The per-frame solve of a take's frames (its blend strength as chosen).
    FrameSolver solver(const PlannedTake& take) const { return FrameSolver(*m_rig, take.solve); }

    const CapturePlanOptions& options() const { return m_options; }
    const RigRuntime& rig() const { return *m_rig; }
    const RigFile& rigFile() const { return *m_rigFile; }

private:
    CapturePlan(const RigRuntime& rig, const RigFile& rigFile, CapturePlanOptions options) : m_rig(&rig), m_rigFile(&rigFile), m_options(std::move(options)) {}
    /// The units `capture` is read in (decideCaptureUnits at the neutral frame).
    CaptureUnits unitsOf(const MarkerSet& capture) const;
    const RigRuntime* m_rig;
    const RigFile* m_rigFile;
    CapturePlanOptions m_options;
};

/// StabilizationOptions from their text form: "auto", "none", "" (the rig's list, else
/// auto) or comma-separated labels.
StabilizationOptions parseStabilization(const std::string& text, double rigidToleranceMetres);

/// "none", "spatial" or "paper"; nullopt for anything else.
std::optional<RetargetMode> parseRetargetMode(const std::string& name);
/// "centre" or "paper-row"; nullopt for anything else.
std::optional<RetargetRadius> parseRetargetRadius(const std::string& name);

}  // namespace fd
