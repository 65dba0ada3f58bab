#include <facedrive/capture/blend_strength.h>

#include <cmath>

#include <facedrive/core/missing_samples.h>
#include <facedrive/runtime/cpu_evaluator.h>

namespace fd {

Result<BlendStrengthChoice> chooseBlendStrength(const RigRuntime& rig, const FeatureFrames& frames, const FrameSolveOptions& solve, int sampleFrames) {
    constexpr double kCandidates[] = {0.0, 0.25, 0.5, 0.75, 1.0};
    BlendStrengthChoice choice;
    if (!rig.supports(DeformationMethod::Blendshapes) || frames.frameCount() == 0) return choice;
    const int count = frames.frameCount(), n = rig.featureCount();
    const int sampled = std::min(count, std::max(1, sampleFrames));
    double squared[std::size(kCandidates)] = {};
    long samples = 0;
    FrameSolveOptions options = solve;
    options.method = DeformationMethod::Blendshapes;
    FrameParams frame;
    FrameScratch scratch;
    std::vector<float> terms;
    for (int s = 0; s < sampled; ++s) {
        const int k = sampled == 1 ? 0 : static_cast<int>(static_cast<long>(s) * (count - 1) / (sampled - 1));
        Eigen::MatrixX3d positions = frames.positions[k];
        for (int i = 0; i < n; ++i) {
            if (isMissing(frames.positions[k].row(i))) continue;
            positions.row(i).setConstant(kMissing);
            for (size_t c = 0; c < std::size(kCandidates); ++c) {
                options.blendshapes.strength = kCandidates[c];
                scratch.previousWeights.resize(0);  // each prediction on its own: no temporal pull
                if (auto prepared = prepareFrame(rig, positions, options, frame, scratch); !prepared) return prepared.error();
                const Eigen::Vector3f predicted = evaluateVertexOnCpu(rig.tables, frame, rig.features[i].vertex, terms);
                squared[c] += (predicted.cast<double>() - frames.positions[k].row(i).transpose()).squaredNorm();
            }
            ++samples;
            positions.row(i) = frames.positions[k].row(i);
        }
    }
    choice.frames = sampled;
    size_t best = std::size(kCandidates) - 1;
    for (size_t c = 0; c < std::size(kCandidates); ++c) {
        const double rms = samples ? std::sqrt(squared[c] / samples) : 0.0;
        choice.errors.emplace_back(kCandidates[c], rms);
        if (squared[c] < squared[best]) best = c;
    }
    choice.strength = kCandidates[best];
    return choice;
}

}  // namespace fd
