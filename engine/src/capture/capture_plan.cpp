#include <facedrive/capture/capture_plan.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <facedrive/capture/marker_filters.h>
#include <facedrive/capture/mocap_reader.h>
#include <facedrive/capture/rigid_markers.h>
#include <facedrive/core/quoted_text.h>
#include <facedrive/core/text_parse.h>
#include <facedrive/core/units.h>

namespace fd {

std::string StabilizationChoice::text() const {
    std::string list;
    for (const auto& label : labels) list += (list.empty() ? "" : ", ") + printable(label);
    return (list.empty() ? "no markers" : list) + " (" + how + ")";
}

StabilizationOptions parseStabilization(const std::string& text, double rigidToleranceMetres) {
    StabilizationOptions o;
    o.rigidToleranceMetres = rigidToleranceMetres;
    if (text == "none") o.mode = StabilizationOptions::Mode::None;
    else if (text == "auto") o.mode = StabilizationOptions::Mode::Auto;
    else if (!text.empty()) {
        o.mode = StabilizationOptions::Mode::Labels;
        for (auto field : splitFields(text, ',')) o.labels.emplace_back(trim(field));
    }
    return o;
}

std::optional<RetargetMode> parseRetargetMode(const std::string& name) {
    if (name == "none") return RetargetMode::None;
    if (name == "spatial") return RetargetMode::Spatial;
    if (name == "paper") return RetargetMode::Paper;
    return std::nullopt;
}

std::optional<RetargetRadius> parseRetargetRadius(const std::string& name) {
    if (name == "centre") return RetargetRadius::PerCenter;
    if (name == "paper-row") return RetargetRadius::PaperPerRow;
    return std::nullopt;
}

Result<StabilizationChoice> chooseStabilizers(const StabilizationOptions& options, const std::vector<std::string>& rigList, const MarkerSet& capture,
                                              const std::string& captureName, const std::string& captureUnits, int neutralFrame) {
    using Mode = StabilizationOptions::Mode;
    StabilizationChoice choice;
    if (options.mode == Mode::None) {
        choice.how = "off";
        return choice;
    }
    std::vector<std::string> names;
    if (options.mode == Mode::Labels) {
        names = options.labels;
        choice.how = "as given";
    } else if (options.mode == Mode::RigListElseAuto && !rigList.empty()) {
        names = rigList;
        choice.how = "the rig's list";
    }
    if (names.empty()) {  // a search of the take
        RigidSetOptions rigid;
        rigid.tolerance = options.rigidToleranceMetres / *metresPerUnit(captureUnits);
        auto found = findRigidMarkers(capture, rigid, captureName);
        if (!found) {
            if (options.mode == Mode::Auto) return found.error();
            choice.how = "off";
            choice.warning = found.error().message;
            return choice;
        }
        char how[96];
        std::snprintf(how, sizeof how, "found: distances constant within %.3g mm over the take", found->spread * *metresPerUnit(captureUnits) * 1000);
        choice.how = how;
        choice.markers = found->markers;
    } else {
        for (const auto& name : names) {
            const int m = capture.markerIndex(name);
            if (m < 0) return makeOptionError(ErrorCode::InvalidInput, "stabilize", quote(name) + " is not a marker of " + captureName);
            choice.markers.push_back(m);
        }
    }
    for (int m : choice.markers) choice.labels.push_back(capture.labels[m]);
    // By default the head is taken out only where the take shows it moving: markers that
    // are not truly rigid (a synthetic take's skin, a real one's least moving) would
    // otherwise move the whole face by their expressions.
    if (options.mode == Mode::RigListElseAuto) {
        const HeadMotion head = measureHeadMotion(capture, choice.markers, neutralFrame);
        if (head.frames > 0 && !head.moves()) {
            const double mm = *metresPerUnit(captureUnits) * 1000;
            char why[256];
            std::snprintf(why, sizeof why,
                          "off: the head does not move in this take (its stabilisation markers, %s, move %.3g mm rigidly at most, %.3g mm with the face)",
                          choice.how.c_str(), head.rigidMax * mm, head.residualMedian * mm);
            choice = {};
            choice.how = why;
        }
    }
    return choice;
}

Result<CapturePlan> CapturePlan::create(const RigRuntime& rig, const RigFile& rigFile, CapturePlanOptions options) {
    if (!options.captureUnits.empty() && !metresPerUnit(options.captureUnits))
        return makeOptionError(ErrorCode::InvalidInput, "captureUnits", quote(options.captureUnits) + " is not mm, cm or m");
    if (!metresPerUnit(rigFile.units)) return makeError(ErrorCode::InvalidInput, rigFile.path + ": units " + quote(rigFile.units) + " are not mm, cm or m");
    if (options.neutralFrame < 0) return makeOptionError(ErrorCode::InvalidInput, "neutralFrame", "the neutral frame is a frame number, 0 or more");
    if (options.smoothFrames < 0) return makeOptionError(ErrorCode::InvalidInput, "smoothFrames", "smoothing takes 0 or more frames");
    if (options.maxGapFrames < 0) return makeOptionError(ErrorCode::InvalidInput, "maxGapFrames", "gaps are filled up to 0 or more frames");
    if (!(options.resampleHz >= 0) || !std::isfinite(options.resampleHz))
        return makeOptionError(ErrorCode::InvalidInput, "resampleHz", "the output rate is a positive number of frames per second");
    if (!(options.maxJump > 0) || !(options.maxDisplacement > 0))
        return makeOptionError(ErrorCode::InvalidInput, options.maxJump > 0 ? "maxDisplacement" : "maxJump",
                               "guard rails are positive fractions of the face's size");
    if (auto checked = checkCleaningOptions(options.clean); !checked) return checked.error();
    if (!(options.stabilize.rigidToleranceMetres > 0)) return makeOptionError(ErrorCode::InvalidInput, "stabilize", "the rigid tolerance is a positive length");
    if (!(options.streamRateHz > 0))
        return makeOptionError(ErrorCode::InvalidInput, "streamRateHz", "the stream's rate is a positive number of frames per second");
    if (usesBlendshapes(options.solve.method) && rig.blendshapes.empty())
        return makeOptionError(ErrorCode::Unsupported, "method",
                               std::string(methodName(options.solve.method)) +
                                   " solves the face's own blendshapes, and this rig has none: give it a basis (`facedrive rig --blendshapes DIR|FILE.glb`, "
                                   "a glTF mesh with morph targets, or a \"blendshapes\" entry in the rig file)");
    if (!rig.supports(options.solve.method))
        return makeOptionError(ErrorCode::Unsupported, "method",
                               std::string("the rig was made without the tables of method ") + methodName(options.solve.method));
    return CapturePlan(rig, rigFile, std::move(options));
}

CaptureUnits decideCaptureUnits(const std::string& given, const MarkerSet& capture, int frame, const std::string& fallback) {
    if (!given.empty()) return {given, "given"};
    if (!capture.units.empty()) return {capture.units, "the file's"};
    if (capture.frameCount() > 0) {
        const int k = std::clamp(frame, 0, capture.frameCount() - 1);
        Eigen::RowVector3d lo = Eigen::RowVector3d::Constant(INFINITY), hi = -lo;
        int present = 0;
        for (int m = 0; m < capture.markerCount(); ++m) {
            if (capture.missing(k, m)) continue;
            lo = lo.cwiseMin(capture.positions.block<1, 3>(k, 3 * m)), hi = hi.cwiseMax(capture.positions.block<1, 3>(k, 3 * m));
            ++present;
        }
        const double diagonal = (hi - lo).norm();
        if (present >= 3)
            if (auto inferred = inferFaceUnits(diagonal)) {
                char how[96];
                std::snprintf(how, sizeof how, "inferred: its markers span %.3g cm", diagonal * *metresPerUnit(*inferred) * 100.0);
                return {*inferred, how};
            }
    }
    return {fallback, "the rig's"};
}

FrameSolver CapturePlan::solver() const {
    FrameSolveOptions solve = m_options.solve;
    solve.blendshapes.strength = m_options.blendStrength.value_or(1.0);
    return FrameSolver(*m_rig, solve);
}

CaptureUnits CapturePlan::unitsOf(const MarkerSet& capture) const {
    return decideCaptureUnits(m_options.captureUnits, capture, m_options.neutralFrame, m_rigFile->units);
}

Result<PlannedTake> CapturePlan::takeFile(const std::string& path) const {
    auto capture = readMocap(path);
    if (!capture) return capture.error();
    return take(std::move(*capture), path);
}

Result<PlannedTake> CapturePlan::take(MarkerSet capture, const std::string& captureName) const {
    const CapturePlanOptions& o = m_options;
    const RigRuntime& rig = *m_rig;
    PlannedTake out;
    for (const auto& w : capture.warnings) out.notices.push_back({captureName + ": " + w, w.find("POINT:UNITS") != std::string::npos ? "captureUnits" : ""});
    if (!o.labelMap.empty())
        if (auto renamed = renameMarkers(capture, o.labelMap, captureName); !renamed)
            return makeOptionError(renamed.error().code, "labelMap", renamed.error().message);
    if (o.resampleHz > 0 && !(capture.rateHz > 0))
        return makeOptionError(ErrorCode::InvalidInput, "resampleHz",
                               captureName + ": resampling needs the capture's rate, and the file gives none (add a time_s column)");
    out.captureUnits = unitsOf(capture);
    if (out.captureUnits.how.rfind("inferred", 0) == 0)
        out.notices.push_back({captureName + " gives no units: read in " + out.captureUnits.units + " (" + out.captureUnits.how + ")", "captureUnits"});
    // Cleaning before smoothing: a moving average would spread a spike over its neighbours.
    const Eigen::MatrixXd skin = skinDistances(rig, capture.labels);
    out.cleaning = cleanMarkers(capture, o.clean, *metresPerUnit(out.captureUnits.units) * 1000.0, &skin);
    if (auto notice = out.cleaning.notice(captureName); !notice.empty()) out.notices.push_back({notice, "clean"});
    smoothMarkers(capture, o.smoothFrames);

    auto match = matchMarkersToFeatures(rig, capture, captureName, &out.unmatched);
    if (!match) return makeOptionError(match.error().code, "labelMap", match.error().message);
    auto stabilization = chooseStabilizers(o.stabilize, m_rigFile->stabilize, capture, captureName, out.captureUnits.units, o.neutralFrame);
    if (!stabilization) return stabilization.error();
    out.stabilization = std::move(*stabilization);
    if (!out.stabilization.warning.empty()) out.notices.push_back({out.stabilization.warning + "; not stabilised", "stabilize"});
    std::erase_if(out.unmatched, [&](const std::string& label) {
        return std::find(out.stabilization.labels.begin(), out.stabilization.labels.end(), label) != out.stabilization.labels.end();
    });
    if (!out.unmatched.empty()) {
        std::string list;
        for (const auto& label : out.unmatched) list += " " + quote(label);
        out.notices.push_back({"marker(s) of " + captureName + " that match no rig feature and do not stabilise:" + list, ""});
    }

    CaptureOptions chain;
    chain.retarget = o.retarget;
    chain.neutralFrame = o.neutralFrame;
    chain.unitScale = *metresPerUnit(out.captureUnits.units) / *metresPerUnit(m_rigFile->units);
    chain.stabilizeMarkers = out.stabilization.markers;
    chain.maxGapFrames = o.maxGapFrames;
    auto frames = captureToFeatures(rig, capture, *match, chain, captureName);
    if (!frames) return frames.error();
    out.frames = std::move(*frames);
    if (out.frames.heldPoseFrames > 0)
        out.notices.push_back({std::to_string(out.frames.heldPoseFrames) +
                                   " frame(s) with fewer than 3 stabilisation markers (or degenerate ones) kept the head pose of the frame before",
                               "stabilize"});
    if (out.frames.gaps.missingSamples > 0)
        out.notices.push_back({std::to_string(out.frames.gaps.missingSamples) + " missing samples in gaps longer than " + std::to_string(o.maxGapFrames) +
                                   " frames: those features are left out of those frames",
                               ""});

    // Guard rails, stated against the face's size.
    const double size = faceSize(rig);
    out.jumpLimit = o.maxJump * size;
    out.jumps = findMarkerJumps(out.frames, out.jumpLimit);
    if (!out.jumps.empty()) {
        std::string text = std::to_string(out.jumps.size()) + " marker jump(s) over " + std::to_string(out.jumpLimit) + " " + m_rigFile->units + " (" +
                           std::to_string(o.maxJump) + " of the face's size) between frames:";
        for (size_t j = 0; j < std::min<size_t>(out.jumps.size(), 10); ++j)
            text += " " + quote(rig.features[out.jumps[j].feature].name) + " at frame " + std::to_string(out.jumps[j].frame);
        if (out.jumps.size() > 10) text += " ...";
        if (o.strict) return makeOptionError(ErrorCode::InvalidInput, "strict", captureName + ": " + text + " (strict: jumps are errors)");
        out.notices.push_back({captureName + ": " + text, "maxJump"});
    }
    out.limits = {o.maxDisplacement * size, o.strict};
    auto solve = solveFor(o.solve.method, out.frames, &out.strength);
    if (!solve) return prefixed(solve.error(), captureName + ": choosing the blendshapes' strength: ");
    out.solve = *solve;
    out.rateHz = capture.rateHz;
    if (o.resampleHz > 0) {
        out.frames = resampleFeatureFrames(out.frames, capture.rateHz, o.resampleHz);
        out.rateHz = o.resampleHz;
    }
    return out;
}

Result<FrameSolveOptions> CapturePlan::solveFor(DeformationMethod method, const FeatureFrames& frames, std::optional<BlendStrengthChoice>* chosen) const {
    const CapturePlanOptions& o = m_options;
    FrameSolveOptions solve = o.solve;
    solve.method = method;
    if (o.blendStrength) solve.blendshapes.strength = *o.blendStrength;
    const BlendChoiceOptions choose{!o.blendStrength && method == DeformationMethod::Blendshapes, o.chooseRegularisers};
    if (!usesBlendshapes(method) || !(choose.strength || choose.regularisers)) return solve;
    auto choice = chooseBlendStrength(*m_rig, frames, solve, choose);
    if (!choice) return choice.error();
    if (chosen) *chosen = *choice;
    return choice->applied(solve);
}

Result<LiveCapture> CapturePlan::live(const MarkerSet* neutralCapture, const std::string& neutralName) const {
    const CapturePlanOptions& o = m_options;
    const RigRuntime& rig = *m_rig;
    using Mode = StabilizationOptions::Mode;
    LiveCaptureOptions live;
    for (const FeaturePoint& f : rig.features) live.columns.push_back(f.name);
    std::vector<std::string> stabilize;
    if (o.stabilize.mode == Mode::Auto)
        return makeOptionError(ErrorCode::Unsupported, "stabilize",
                               "a search for the rigid markers needs a whole take; a live stream takes their labels (or the rig's list)");
    if (o.stabilize.mode == Mode::Labels) stabilize = o.stabilize.labels;
    if (o.stabilize.mode == Mode::RigListElseAuto) stabilize = m_rigFile->stabilize;
    for (const std::string& label : stabilize) {
        auto at = std::find(live.columns.begin(), live.columns.end(), label);
        live.stabilizers.push_back(static_cast<int>(at - live.columns.begin()));
        if (at == live.columns.end()) live.columns.push_back(label);
    }
    live.maxGapFrames = o.maxGapFrames;
    live.retarget = o.retarget;
    live.oneEuro = o.oneEuro;
    live.rateHz = o.streamRateHz;
    std::string units = o.captureUnits.empty() ? m_rigFile->units : o.captureUnits;
    if (neutralCapture) {  // the neutral frame from a capture of its own, in the tracker's labels renamed as a take is
        MarkerSet neutral = *neutralCapture;
        if (!o.labelMap.empty())
            if (auto renamed = renameMarkers(neutral, o.labelMap, neutralName); !renamed)
                return makeOptionError(renamed.error().code, "labelMap", renamed.error().message);
        units = unitsOf(neutral).units;
        const int k = o.neutralFrame;
        if (k >= neutral.frameCount())
            return makeOptionError(
                ErrorCode::InvalidInput, "neutralFrame",
                neutralName + ": neutral frame " + std::to_string(k) + " out of range (the capture has " + std::to_string(neutral.frameCount()) + " frames)");
        const double scale = *metresPerUnit(units) / *metresPerUnit(m_rigFile->units);
        FrameMarkers markers(static_cast<Eigen::Index>(live.columns.size()), 3);
        for (size_t i = 0; i < live.columns.size(); ++i) {
            const int m = neutral.markerIndex(live.columns[i]);
            if (m < 0) return makeError(ErrorCode::InvalidInput, neutralName + ": no marker labelled " + quote(live.columns[i]));
            markers.row(static_cast<Eigen::Index>(i)) = scale * neutral.positions.block<1, 3>(k, 3 * m);
        }
        live.neutral = std::move(markers);
    }
    live.unitScale = *metresPerUnit(units) / *metresPerUnit(m_rigFile->units);
    live.clean = o.clean;
    live.mmPerUnit = *metresPerUnit(m_rigFile->units) * 1000.0;
    // A label map renames what the tracker sends: the columns answer to its labels.
    for (const auto& [from, to] : o.labelMap) {
        auto at = std::find(live.columns.begin(), live.columns.end(), to);
        if (at != live.columns.end()) *at = from;
    }
    return LiveCapture(rig, std::move(live));
}

}  // namespace fd
