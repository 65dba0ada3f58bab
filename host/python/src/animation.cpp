// Animating: a whole capture through the library's capture plan into arrays (and any file
// the command line writes), frame by frame from feature positions, and the comparison
// with dense truth.
#include <pybind11/stl.h>

#include <facedrive/capture/capture_plan.h>
#include <facedrive/capture/mocap_reader.h>
#include <facedrive/core/units.h>
#include <facedrive/io/animation.h>
#include <facedrive/io/weight_tracks.h>
#include <facedrive/standalone/evaluator_backend.h>
#include <facedrive/toolkit/fidelity.h>
#include <facedrive/video/video_capture.h>
#include "bindings.h"
#include "buffers.h"
#include "errors.h"
#include "rig_handle.h"

namespace fd::python {
namespace {

/// Hands every frame an evaluator writes to `frames` as well (one pass makes a file and the arrays).
class CollectingEvaluator : public Evaluator {
public:
    CollectingEvaluator(Evaluator& inner, std::vector<float>& frames, size_t floatsPerFrame) : m_inner(inner), m_frames(frames), m_floats(floatsPerFrame) {}
    Result<void> evaluate(const FrameParams& frame, float* positions, float* normals) override {
        auto done = m_inner.evaluate(frame, positions, normals);
        if (done) m_frames.insert(m_frames.end(), positions, positions + m_floats);
        return done;
    }
    std::string description() const override { return m_inner.description(); }

private:
    Evaluator& m_inner;
    std::vector<float>& m_frames;
    size_t m_floats;
};

DeformationMethod methodOf(const std::string& name, const RigHandle& rig) {
    if (name.empty()) return rig.runtime().defaultMethod();
    auto m = parseMethod(name);
    if (!m) throw FacedriveError("method: " + name + " is not a method (hybrid, pbw, rbf, grbf, biharmonic, blendshapes, blendshapes-only)");
    return *m;
}

standalone::EvaluatorBackend backendFor(const std::string& name, const RigHandle& rig, bool validation) {
    standalone::StandaloneDeviceOptions device;
    device.validation = validation;
    return unwrap(standalone::makeEvaluatorBackend(name, rig.runtime().tables, device));
}

std::vector<std::string> validationMessages(const standalone::EvaluatorBackend& backend) {
    return backend.device ? backend.device->validationMessages() : std::vector<std::string>{};
}

struct AnimateArgs {
    std::string out, weightsOut, method;
    double alpha = -1;
    std::string backend = "cpu";
    bool validation = false;
    std::map<std::string, std::string> labelMap;
    std::string mocapUnits;
    int neutralFrame = 0, smooth = 0, maxGap = 10;
    double fps = 0;
    std::string stabilize;
    double rigidToleranceMm = 2.0;
    std::string retarget = "spatial", retargetRadius = "centre";
    double maxJump = 0.1, maxDisplacement = 0.25;
    bool strict = false;
    std::optional<double> blendshapeStrength;
    BlendshapeSolveOptions blendshapes;
    bool chooseRegularisers = true;  // neither blendshape_l2 nor blendshape_l1 given
    std::string clean = "repair";
    double cleanSpikeMm = CleaningOptions{}.spikeMm, cleanJumpMm = CleaningOptions{}.jumpMm;
    double fov = 0.0;                                      // a video's camera (0: the landmark file's, else a webcam's)
    ContourLandmarks jawLine = ContourLandmarks::Exclude;  // a video's jaw-line landmarks
};

/// What cleaning found: the totals and, per marker with a finding, its frame spans.
py::dict cleaningDict(const CleaningReport& r) {
    py::dict d;
    d["mode"] = cleaningModeName(r.mode);
    d["rejected_samples"] = r.rejectedSamples();
    d["frozen_samples"] = r.frozenSamples();
    d["max_jitter_mm"] = r.maxJitterMm();
    const auto spans = [](const std::vector<FrameSpan>& s) {
        py::list out;
        for (const FrameSpan& f : s) out.append(py::make_tuple(f.first, f.last));
        return out;
    };
    py::dict markers;
    for (const MarkerCleaning& m : r.markers) {
        if (m.rejected.empty() && m.frozen.empty() && m.swaps == 0 && m.smoothing == 0) continue;
        py::dict c;
        c["rejected"] = spans(m.rejected), c["frozen"] = spans(m.frozen), c["swaps"] = m.swaps, c["jitter_mm"] = m.jitterMm, c["smoothing"] = m.smoothing;
        markers[py::str(m.label)] = c;
    }
    d["markers"] = markers;
    py::list swaps;
    for (const MarkerSwap& s : r.swaps) swaps.append(py::make_tuple(r.markers[s.a].label, r.markers[s.b].label, s.frames.first, s.frames.last));
    d["swaps"] = swaps;
    py::list jumps;
    for (const UnresolvedJump& j : r.jumps) jumps.append(py::make_tuple(r.markers[j.marker].label, j.frame, j.mm));
    d["jumps"] = jumps;
    return d;
}

py::dict animate(const RigHandle& rig, const std::string& mocap, const AnimateArgs& a) {
    CapturePlanOptions options;
    options.labelMap = a.labelMap;
    options.captureUnits = a.mocapUnits;
    options.neutralFrame = a.neutralFrame;
    options.smoothFrames = a.smooth;
    options.maxGapFrames = a.maxGap;
    options.resampleHz = a.fps;
    options.stabilize = parseStabilization(a.stabilize, a.rigidToleranceMm * 0.001);
    const auto mode = parseRetargetMode(a.retarget);
    if (!mode) throw FacedriveError("retarget: " + a.retarget + " is not a retargeting (spatial, paper or none)");
    const auto radius = parseRetargetRadius(a.retargetRadius);
    if (!radius) throw FacedriveError("retarget_radius: " + a.retargetRadius + " is not a kernel radius (centre or paper-row)");
    options.retarget.mode = *mode, options.retarget.radius = *radius;
    options.maxJump = a.maxJump, options.maxDisplacement = a.maxDisplacement, options.strict = a.strict;
    options.solve.method = methodOf(a.method, rig);
    options.solve.alpha = a.alpha >= 0 ? a.alpha : rig.file().alpha.value_or(0.5);
    options.solve.blendshapes = a.blendshapes;
    options.blendStrength = a.blendshapeStrength;
    options.chooseRegularisers = a.chooseRegularisers;
    const auto cleaning = parseCleaningMode(a.clean);
    if (!cleaning) throw FacedriveError("clean: " + a.clean + " is not a cleaning (repair, report or none)");
    options.clean.mode = *cleaning, options.clean.spikeMm = a.cleanSpikeMm, options.clean.jumpMm = a.cleanJumpMm;
    if (!a.weightsOut.empty() && !usesBlendshapes(options.solve.method))
        throw FacedriveError("weights_out: writes the weights of a blendshape method (blendshapes, blendshapes-only)");

    // The work without the interpreter's lock; its results after.
    PlannedTake take;
    AnimationStats stats;
    std::vector<float> positions;
    std::string description;
    std::vector<std::string> messages;
    const int vertices = rig.runtime().mesh.vertexCount();
    {
        py::gil_scoped_release release;
        std::optional<MarkerSet> lifted;  // a video or landmark file: lifted onto the rig's landmarks first
        if (video::isVideoCapture(mocap)) {
            LiftOptions lift;
            lift.fovDegrees = a.fov, lift.neutralFrame = a.neutralFrame, lift.solve = a.blendshapes;
            lift.contour = a.jawLine;
            lifted = unwrap(video::videoCapture(mocap, rig.runtime(), rig.file(), lift, options)).lifted.markers;
        }
        const CapturePlan plan = unwrap(CapturePlan::create(rig.runtime(), rig.file(), std::move(options)));
        take = unwrap(lifted ? plan.take(std::move(*lifted), mocap) : plan.takeFile(mocap));
        standalone::EvaluatorBackend backend = backendFor(a.backend, rig, a.validation);
        positions.reserve(static_cast<size_t>(take.frames.frameCount()) * vertices * 3);
        CollectingEvaluator evaluator(*backend.evaluator, positions, static_cast<size_t>(vertices) * 3);
        FrameSolver solver = plan.solver(take);
        GltfExportOptions gltf;
        gltf.rateHz = take.rateHz;
        gltf.metresPerUnit = *metresPerUnit(rig.file().units);
        stats = unwrap(a.out.empty() ? evaluateAnimation(
                                           solver, evaluator, take.frames, [](const std::vector<float>&) {}, {}, take.limits)
                                     : writeAnimation(solver, evaluator, take.frames, a.out, {}, take.limits, gltf));
        if (!a.weightsOut.empty()) unwrap(writeWeightsCsv(a.weightsOut, rig.runtime().blendshapes.names, stats.weights, take.rateHz));
        description = evaluator.description();
        messages = validationMessages(backend);
    }
    const int frames = take.frames.frameCount();
    py::dict d;
    d["positions"] = Buffer(std::move(positions), {frames, vertices, 3});
    const int shapes = rig.runtime().blendshapes.shapeCount();
    if (!stats.weights.empty()) {
        std::vector<float> weights;
        for (const auto& w : stats.weights) weights.insert(weights.end(), w.begin(), w.end());
        d["weights"] = Buffer(std::move(weights), {frames, shapes});
    } else {
        d["weights"] = py::none();
    }
    const int n = rig.runtime().featureCount();
    std::vector<double> features(static_cast<size_t>(frames) * n * 3);
    for (int k = 0; k < frames; ++k)
        for (int i = 0; i < n; ++i)
            for (int c = 0; c < 3; ++c) features[(static_cast<size_t>(k) * n + i) * 3 + c] = take.frames.positions[k](i, c);
    d["features"] = Buffer(std::move(features), {frames, n, 3});
    d["rate_hz"] = take.rateHz > 0 ? py::cast(take.rateHz) : py::none();
    d["method"] = methodName(take.solve.method);
    d["alpha"] = take.solve.alpha;
    d["blend_strength"] = take.solve.method == DeformationMethod::Blendshapes ? py::cast(take.solve.blendshapes.strength) : py::none();
    py::list notices;
    for (const CaptureNotice& notice : take.notices) notices.append(notice.option.empty() ? notice.message : keywordOf(notice.option) + ": " + notice.message);
    d["notices"] = notices;
    std::vector<int> implausible;
    for (const ImplausibleFrame& f : stats.implausible) implausible.push_back(f.frame);
    d["implausible_frames"] = implausible;
    d["max_displacement"] = stats.maxDisplacement;
    d["mocap_units"] = take.captureUnits.units;
    d["stabilize"] = take.stabilization.labels;
    d["cleaning"] = cleaningDict(take.cleaning);
    d["evaluator"] = description;
    d["validation_messages"] = messages;
    return d;
}

/// Frame by frame: feature positions (the rig's order and units, NaN rows missing) in,
/// vertex positions out, on one evaluator, the solve warm-started from the previous frame.
class Animator {
public:
    Animator(RigHandle rig, const std::string& method, double alpha, const std::string& backend, bool validation, double blendshapeStrength)
        : m_rig(std::move(rig)), m_backend(backendFor(backend, m_rig, validation)), m_solver(m_rig.runtime(), solveOptions(method, alpha, blendshapeStrength)) {
        if (!m_rig.runtime().supports(m_solver.options().method))
            throw FacedriveError(std::string("method: the rig was loaded without the tables of ") + methodName(m_solver.options().method) +
                                 " (load_rig(..., methods=\"" + methodName(m_solver.options().method) + "\"))");
        if (usesBlendshapes(m_solver.options().method) && m_rig.runtime().blendshapes.empty())
            throw FacedriveError("method: the rig has no blendshapes (rig(..., blendshapes=...) or a glTF mesh with morph targets)");
        m_positions.resize(static_cast<size_t>(m_rig.runtime().mesh.vertexCount()) * 3);
        m_normals.resize(m_positions.size());
    }

    py::object evaluate(const py::buffer& features, bool normals) {
        const Eigen::MatrixX3d targets = matrixFrom(features, "features", m_rig.runtime().featureCount());
        {
            py::gil_scoped_release release;
            unwrap(m_solver.solve(targets, m_frame));
            unwrap(m_backend.evaluator->evaluate(m_frame, m_positions.data(), normals ? m_normals.data() : nullptr));
        }
        const py::ssize_t v = m_rig.runtime().mesh.vertexCount();
        Buffer positions(m_positions, {v, 3});
        if (!normals) return py::cast(std::move(positions));
        return py::make_tuple(std::move(positions), Buffer(m_normals, {v, 3}));
    }

    std::vector<float> weights() const { return m_frame.weights; }
    void reset() { m_solver.reset(); }
    std::string description() const { return m_backend.evaluator->description(); }
    std::vector<std::string> messages() const { return validationMessages(m_backend); }
    std::string method() const { return methodName(m_solver.options().method); }

private:
    FrameSolveOptions solveOptions(const std::string& method, double alpha, double strength) const {
        FrameSolveOptions o;
        o.method = methodOf(method, m_rig);
        o.alpha = alpha >= 0 ? alpha : m_rig.file().alpha.value_or(0.5);
        o.blendshapes.strength = strength;
        return o;
    }

    RigHandle m_rig;
    standalone::EvaluatorBackend m_backend;
    FrameSolver m_solver;
    FrameParams m_frame;
    std::vector<float> m_positions, m_normals;
};

py::dict figures(const toolkit::ErrorFigures& f) {
    py::dict d;
    d["unexplained_motion"] = f.unexplainedMotion;
    d["mean_error"] = f.meanError;
    d["p95_error"] = f.p95Error;
    d["max_error"] = f.maxError;
    d["vertices"] = f.vertices;
    return d;
}

py::dict compareWithTruth(const py::buffer& predicted, const py::buffer& truth, const py::buffer& rest, double movingThreshold) {
    const Eigen::MatrixX3d restMatrix = matrixFrom(rest, "rest");
    const py::ssize_t v = restMatrix.rows();
    const auto predictedFrames = framesFrom(predicted, "predicted", v);
    PointCache truthCache;
    truthCache.pointCount = static_cast<int>(v);
    truthCache.samples = framesFrom(truth, "truth", v);
    if (truthCache.samples.size() != predictedFrames.size())
        throw py::value_error("truth: " + std::to_string(predictedFrames.size()) + " frames are needed (as predicted), it has " +
                              std::to_string(truthCache.samples.size()));
    std::vector<float> restFloats(static_cast<size_t>(v) * 3);
    for (py::ssize_t i = 0; i < v; ++i)
        for (int c = 0; c < 3; ++c) restFloats[3 * i + c] = static_cast<float>(restMatrix(i, c));
    const toolkit::FidelityReport report = toolkit::compareWithTruth(predictedFrames, truthCache, restFloats, movingThreshold);
    py::dict d;
    d["all"] = figures(report.all);
    d["moving"] = figures(report.moving);
    d["vertex_rms"] = Buffer(std::vector<double>(report.vertexRms), {v});
    return d;
}

}  // namespace

void bindAnimation(py::module_& m) {
    m.def(
        "animate",
        [](const RigHandle& rig, const std::string& mocap, const std::string& out, const std::string& weightsOut, const std::string& method, double alpha,
           const std::string& backend, bool validation, const std::map<std::string, std::string>& labelMap, const std::string& mocapUnits, int neutralFrame,
           int smooth, double fps, int maxGap, const std::string& stabilize, double rigidToleranceMm, const std::string& retarget,
           const std::string& retargetRadius, double maxJump, double maxDisplacement, bool strict, std::optional<double> blendshapeStrength,
           std::optional<double> l2, std::optional<double> l1, double temporal, double symmetry, const std::string& clean, double cleanSpike, double cleanJump,
           double fov, const std::string& jawLine) {
            AnimateArgs a;
            a.out = out, a.weightsOut = weightsOut, a.method = method, a.alpha = alpha, a.backend = backend, a.validation = validation;
            a.labelMap = labelMap, a.mocapUnits = mocapUnits, a.neutralFrame = neutralFrame, a.smooth = smooth, a.fps = fps, a.maxGap = maxGap;
            a.stabilize = stabilize, a.rigidToleranceMm = rigidToleranceMm, a.retarget = retarget, a.retargetRadius = retargetRadius;
            a.maxJump = maxJump, a.maxDisplacement = maxDisplacement, a.strict = strict, a.blendshapeStrength = blendshapeStrength;
            a.chooseRegularisers = !l2 && !l1;
            a.blendshapes.l2 = l2.value_or(a.blendshapes.l2), a.blendshapes.l1 = l1.value_or(a.blendshapes.l1);
            a.blendshapes.temporal = temporal, a.blendshapes.symmetry = symmetry;
            a.clean = clean, a.cleanSpikeMm = cleanSpike, a.cleanJumpMm = cleanJump;
            const auto contour = parseContourLandmarks(jawLine);
            if (!contour) throw FacedriveError("jaw_line: " + jawLine + " is neither exclude nor fixed");
            a.fov = fov, a.jawLine = *contour;
            return animate(rig, mocap, a);
        },
        py::arg("rig"), py::arg("mocap"), py::arg("out") = "", py::arg("weights_out") = "", py::arg("method") = "", py::arg("alpha") = -1.0,
        py::arg("backend") = "cpu", py::arg("validation") = false, py::arg("label_map") = std::map<std::string, std::string>{}, py::arg("mocap_units") = "",
        py::arg("neutral_frame") = 0, py::arg("smooth") = 0, py::arg("fps") = 0.0, py::arg("max_gap") = 10, py::arg("stabilize") = "",
        py::arg("rigid_tolerance_mm") = 2.0, py::arg("retarget") = "spatial", py::arg("retarget_radius") = "centre", py::arg("max_jump") = 0.1,
        py::arg("max_displacement") = 0.25, py::arg("strict") = false, py::arg("blendshape_strength") = py::none(), py::arg("blendshape_l2") = py::none(),
        py::arg("blendshape_l1") = py::none(), py::arg("blendshape_temporal") = 0.0, py::arg("blendshape_symmetry") = 0.0, py::arg("clean") = "repair",
        py::arg("clean_spike") = CleaningOptions{}.spikeMm, py::arg("clean_jump") = CleaningOptions{}.jumpMm, py::arg("fov") = 0.0,
        py::arg("jaw_line") = "exclude",
        "Animates a whole capture (markers, a video or a landmark file) as `facedrive animate` does (and writes `out` and `weights_out` as it does)");
    py::class_<Animator>(m, "Animator", "Frame by frame: feature positions in, vertex positions out")
        .def(py::init<RigHandle, const std::string&, double, const std::string&, bool, double>(), py::arg("rig"), py::arg("method") = "",
             py::arg("alpha") = -1.0, py::arg("backend") = "cpu", py::arg("validation") = false, py::arg("blendshape_strength") = 1.0)
        .def("evaluate", &Animator::evaluate, py::arg("features"), py::arg("normals") = false)
        .def_property_readonly("weights", &Animator::weights)
        .def_property_readonly("evaluator", &Animator::description)
        .def_property_readonly("method", &Animator::method)
        .def_property_readonly("validation_messages", &Animator::messages)
        .def("reset", &Animator::reset);
    m.def("compare_with_truth", &compareWithTruth, py::arg("predicted"), py::arg("truth"), py::arg("rest"), py::arg("moving_threshold") = 0.05,
          "Unexplained motion and error figures of predicted frames against dense truth");
}

}  // namespace fd::python
