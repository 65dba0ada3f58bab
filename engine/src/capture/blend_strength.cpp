#include <facedrive/capture/blend_strength.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include <facedrive/core/missing_samples.h>
#include <facedrive/runtime/cpu_evaluator.h>

namespace fd {

FrameSolveOptions BlendStrengthChoice::applied(FrameSolveOptions solve) const {
    solve.blendshapes.strength = strength;
    solve.blendshapes.l2 *= regularisation, solve.blendshapes.l1 *= regularisation;
    return solve;
}

Result<BlendStrengthChoice> chooseBlendStrength(const RigRuntime& rig, const FeatureFrames& frames, const FrameSolveOptions& solve,
                                                const BlendChoiceOptions& choose) {
    BlendStrengthChoice choice;
    choice.strength = solve.blendshapes.strength;
    if (!usesBlendshapes(solve.method) || !rig.supports(solve.method) || frames.frameCount() == 0) return choice;
    std::vector<double> strengths{solve.blendshapes.strength}, scales{1.0};
    if (choose.strength && solve.method == DeformationMethod::Blendshapes) strengths.assign(std::begin(kBlendStrengths), std::end(kBlendStrengths));
    if (choose.regularisers) scales.assign(std::begin(kRegularisationScales), std::end(kRegularisationScales));
    const int count = frames.frameCount(), n = rig.featureCount();
    const int sampled = std::min(count, std::max(1, choose.sampleFrames));
    const size_t candidates = strengths.size() * scales.size();
    // Frame by frame on the threads (each its own buffers), summed in frame order after: the
    // same choice on any number of threads.
    std::vector<double> perFrame(static_cast<size_t>(sampled) * candidates, 0.0);
    std::vector<long> perFrameSamples(static_cast<size_t>(sampled), 0);
    std::vector<std::optional<Error>> failed(static_cast<size_t>(sampled));
#pragma omp parallel
    {
        FrameParams frame;
        FrameScratch scratch;
        std::vector<float> terms;
#pragma omp for schedule(dynamic, 1)
        for (int s = 0; s < sampled; ++s) {
            const int k = sampled == 1 ? 0 : static_cast<int>(static_cast<long>(s) * (count - 1) / (sampled - 1));
            double* squared = &perFrame[static_cast<size_t>(s) * candidates];
            Eigen::MatrixX3d positions = frames.positions[k];
            for (int i = 0; i < n && !failed[s]; ++i) {
                if (isMissing(frames.positions[k].row(i))) continue;
                positions.row(i).setConstant(kMissing);
                for (size_t r = 0; r < scales.size() && !failed[s]; ++r)
                    for (size_t c = 0; c < strengths.size(); ++c) {
                        FrameSolveOptions options = BlendStrengthChoice{strengths[c], scales[r], {}, 0}.applied(solve);
                        // Each prediction on its own (no temporal pull); the strengths after the
                        // first solve the same weights, from where the first left them.
                        options.blendshapes.temporal = 0.0;
                        if (c == 0) scratch.previousWeights.resize(0);
                        else scratch.previousWeights = scratch.weights;
                        if (auto prepared = prepareFrame(rig, positions, options, frame, scratch); !prepared) {
                            failed[s] = prepared.error();
                            break;
                        }
                        const Eigen::Vector3f predicted = evaluateVertexOnCpu(rig.tables, frame, rig.features[i].vertex, terms);
                        squared[r * strengths.size() + c] += (predicted.cast<double>() - frames.positions[k].row(i).transpose()).squaredNorm();
                    }
                ++perFrameSamples[s];
                positions.row(i) = frames.positions[k].row(i);
            }
        }
    }
    std::vector<double> squared(candidates, 0.0);
    long samples = 0;
    for (int s = 0; s < sampled; ++s) {
        if (failed[s]) return *failed[s];
        for (size_t c = 0; c < candidates; ++c) squared[c] += perFrame[static_cast<size_t>(s) * candidates + c];
        samples += perFrameSamples[s];
    }
    choice.frames = sampled;
    // The best strength with the regularisers as given (only a smaller error moves it from
    // the largest), then another scale only where it predicts clearly better.
    const size_t asGiven = static_cast<size_t>(std::find(scales.begin(), scales.end(), 1.0) - scales.begin());
    size_t best = asGiven * strengths.size() + strengths.size() - 1;
    for (size_t c = 0; c < strengths.size(); ++c)
        if (squared[asGiven * strengths.size() + c] < squared[best]) best = asGiven * strengths.size() + c;
    const double clearly = (1.0 - kClearlyBetter) * (1.0 - kClearlyBetter);  // on squared errors
    size_t other = best;
    for (size_t at = 0; at < candidates; ++at)
        if (at / strengths.size() != asGiven && squared[at] < squared[other]) other = at;
    if (other != best && squared[other] < clearly * squared[best]) best = other;
    for (size_t r = 0; r < scales.size(); ++r)
        for (size_t c = 0; c < strengths.size(); ++c)
            choice.errors.push_back({strengths[c], scales[r], samples ? std::sqrt(squared[r * strengths.size() + c] / samples) : 0.0});
    choice.strength = choice.errors[best].strength, choice.regularisation = choice.errors[best].regularisation;
    return choice;
}

}  // namespace fd
