#include <facedrive/deform/frame_params.h>
#include <facedrive/core/missing_samples.h>
#include <facedrive/core/quoted_text.h>

#include <optional>

namespace fd {
namespace {

std::vector<float> toFloats(const Eigen::MatrixX3d& m) {
    std::vector<float> out(static_cast<size_t>(m.rows()) * 3);
    for (Eigen::Index r = 0; r < m.rows(); ++r)
        for (int c = 0; c < 3; ++c) out[3 * r + c] = static_cast<float>(m(r, c));
    return out;
}

}  // namespace

Result<FrameParams> prepareFrame(const RigRuntime& rig, const Eigen::MatrixX3d& featurePositions, DeformationMethod method, double alpha) {
    const int n = rig.featureCount();
    if (featurePositions.rows() != n)
        return makeError(ErrorCode::InvalidInput, "frame has " + std::to_string(featurePositions.rows()) + " feature positions, rig has " + std::to_string(n));
    const std::vector<bool> mask = presentRows(featurePositions);
    Eigen::MatrixX3d s = featurePositions - rig.featureRest;  // NaN rows where missing
    for (int i = 0; i < n; ++i)
        if (mask[i] && !s.row(i).allFinite()) return makeError(ErrorCode::InvalidInput, "feature " + quote(rig.features[i].name) + ": infinite position");
    Eigen::MatrixX3d known = s;
    for (int i = 0; i < n; ++i)
        if (!mask[i]) known.row(i).setZero();
    FrameParams frame;
    frame.method = method;
    frame.alpha = static_cast<float>(method == DeformationMethod::Pbw ? 1.0 : method == DeformationMethod::Rbf ? 0.0 : alpha);
    frame.displacement = toFloats(known);
    frame.featurePosition = toFloats(rig.featureRest + known);
    frame.present.resize(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) frame.present[i] = mask[i] ? 1.0f : 0.0f;
    frame.globalCoeff.assign(static_cast<size_t>(n) * 3, 0.0f);
    frame.grbfCoeff.assign(static_cast<size_t>(n) * 3, 0.0f);

    if (method == DeformationMethod::Hybrid || method == DeformationMethod::Rbf) {
        auto c = rig.global.solvePresent(s);
        if (!c) return c.error();
        frame.globalCoeff = toFloats(*c);
    }
    if (method == DeformationMethod::Grbf) {
        if (!rig.supports(method)) return makeError(ErrorCode::Unsupported, "this rig was built without the GRBF table");
        auto c = rig.grbf->solvePresent(s);
        if (!c) return c.error();
        frame.grbfCoeff = toFloats(*c);
    }
    if (method == DeformationMethod::Biharmonic) {
        if (!rig.supports(method)) return makeError(ErrorCode::Unsupported, "this rig was built without the biharmonic weights");
        auto completed = rig.biharmonicEnergy->completeMissing(s);
        if (!completed) return completed.error();
        frame.displacement = toFloats(*completed);
    }
    return frame;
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
