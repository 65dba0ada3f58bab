#include <facedrive/core/missing_samples.h>
#include <facedrive/core/quoted_text.h>
#include <facedrive/runtime/frame_params.h>

#include <algorithm>
#include <optional>

namespace fd {
namespace {

void toFloats(const Eigen::MatrixX3d& m, std::vector<float>& out) {
    out.resize(static_cast<size_t>(m.rows()) * 3);
    for (Eigen::Index r = 0; r < m.rows(); ++r)
        for (int c = 0; c < 3; ++c) out[3 * r + c] = static_cast<float>(m(r, c));
}

}  // namespace

Result<FrameParams> prepareFrame(const RigRuntime& rig, const Eigen::MatrixX3d& featurePositions, DeformationMethod method, double alpha) {
    FrameParams frame;
    FrameScratch scratch;
    if (auto prepared = prepareFrame(rig, featurePositions, method, alpha, frame, scratch); !prepared) return prepared.error();
    return frame;
}

Result<void> prepareFrame(const RigRuntime& rig, const Eigen::MatrixX3d& featurePositions, DeformationMethod method, double alpha, FrameParams& frame,
                          FrameScratch& scratch) {
    FrameSolveOptions options;
    options.method = method;
    options.alpha = alpha;
    return prepareFrame(rig, featurePositions, options, frame, scratch);
}

Result<void> prepareFrame(const RigRuntime& rig, const Eigen::MatrixX3d& featurePositions, const FrameSolveOptions& options, FrameParams& frame,
                          FrameScratch& scratch) {
    const DeformationMethod method = options.method;
    const double alpha = options.alpha;
    const int n = rig.featureCount();
    if (featurePositions.rows() != n)
        return makeError(ErrorCode::InvalidInput, "frame has " + std::to_string(featurePositions.rows()) + " feature positions, rig has " + std::to_string(n));
    Eigen::MatrixX3d& s = scratch.s;  // NaN rows where missing
    s = featurePositions - rig.featureRest;
    Eigen::MatrixX3d& known = scratch.known;
    known = s;
    frame.present.resize(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
        const bool present = !isMissing(featurePositions.row(i));
        if (present && !s.row(i).allFinite()) return makeError(ErrorCode::InvalidInput, "feature " + quote(rig.features[i].name) + ": infinite position");
        if (!present) known.row(i).setZero();
        frame.present[i] = present ? 1.0f : 0.0f;
    }
    frame.method = method;
    frame.alpha = static_cast<float>(method == DeformationMethod::Pbw ? 1.0 : method == DeformationMethod::Rbf ? 0.0 : alpha);
    toFloats(known, frame.displacement);
    scratch.solved = rig.featureRest + known;
    toFloats(scratch.solved, frame.featurePosition);
    frame.globalCoeff.assign(static_cast<size_t>(n) * 3, 0.0f);
    frame.grbfCoeff.assign(static_cast<size_t>(n) * 3, 0.0f);
    frame.weights.clear();

    if (method == DeformationMethod::Hybrid || method == DeformationMethod::Rbf) {
        if (auto c = rig.global.solvePresent(s, scratch.solved, scratch.solve); !c) return c.error();
        toFloats(scratch.solved, frame.globalCoeff);
    }
    if (method == DeformationMethod::Grbf) {
        if (!rig.supports(method)) return makeError(ErrorCode::Unsupported, "this rig was built without the GRBF table");
        if (auto c = rig.grbf->solvePresent(s, scratch.solved, scratch.solve); !c) return c.error();
        toFloats(scratch.solved, frame.grbfCoeff);
    }
    if (usesBlendshapes(method)) {
        if (!rig.supports(method))
            return makeError(ErrorCode::Unsupported,
                             rig.blendshapes.empty()
                                 ? "this rig has no blendshapes (give its rig a basis: a glTF file with morph targets, or a folder of OBJ shapes)"
                                 : "this rig was built without the biharmonic weights its residual needs");
        const BlendshapeBasis& basis = rig.blendshapes;
        if (auto solved = solveBlendshapeWeights(basis, s, options.blendshapes, scratch.previousWeights, scratch.weights, scratch.blend); !solved)
            return solved.error();
        scratch.previousWeights = scratch.weights;
        if (method == DeformationMethod::Blendshapes) scratch.weights *= std::clamp(options.blendshapes.strength, 0.0, 1.0);
        frame.weights.resize(scratch.weights.size());
        for (Eigen::Index k = 0; k < scratch.weights.size(); ++k) frame.weights[k] = static_cast<float>(scratch.weights[k]);
        // What the shapes leave at the present features; the missing ones completed.
        Eigen::MatrixX3d& residual = scratch.known;
        scratch.fitted.noalias() = basis.featureDeltas * scratch.weights;
        for (int i = 0; i < n; ++i) residual.row(i) = s.row(i) - scratch.fitted.segment<3>(3 * i).transpose();
        if (method == DeformationMethod::BlendshapesOnly) residual.setZero();
        else if (auto completed = rig.biharmonicEnergy->completeMissing(residual, scratch.solved, scratch.solve); !completed) return completed.error();
        else residual = scratch.solved;
        toFloats(residual, frame.displacement);
    }
    if (method == DeformationMethod::Biharmonic) {
        if (!rig.supports(method)) return makeError(ErrorCode::Unsupported, "this rig was built without the biharmonic weights");
        if (auto completed = rig.biharmonicEnergy->completeMissing(s, scratch.solved, scratch.solve); !completed) return completed.error();
        toFloats(scratch.solved, frame.displacement);
    }
    return {};
}

Result<void> prepareFrames(const std::vector<FrameRequest>& requests, std::vector<FrameParams>& frames) {
    const int count = static_cast<int>(requests.size());
    frames.resize(requests.size());
    std::vector<std::optional<Error>> errors(requests.size());
#pragma omp parallel for schedule(dynamic)
    for (int i = 0; i < count; ++i) {
        const FrameRequest& r = requests[i];
        auto frame = prepareFrame(*r.rig, *r.featurePositions, r.method, r.alpha);
        if (frame) frames[i] = std::move(*frame);
        else errors[i] = frame.error();
    }
    for (int i = 0; i < count; ++i)
        if (errors[i]) {
            Error e = *errors[i];
            e.message = "face " + std::to_string(i) + ": " + e.message;
            return e;
        }
    return {};
}

}  // namespace fd
