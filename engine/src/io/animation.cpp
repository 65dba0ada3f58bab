#include <facedrive/io/animation.h>

#include <cctype>
#include <chrono>
#include <cmath>

#include <facedrive/core/atomic_file.h>
#include <facedrive/io/mdd_cache.h>
#include <facedrive/io/obj_sequence.h>
#include <facedrive/io/point_cache.h>
#include <facedrive/runtime/frame_params.h>

namespace fd {

Result<AnimationStats> evaluateAnimation(FrameSolver& solver, Evaluator& evaluator, const FeatureFrames& featureFrames, const FrameSink& sink,
                                         const Progress& progress, const PlausibilityLimits& limits) {
    using Clock = std::chrono::steady_clock;
    const RigRuntime& rig = solver.rig();
    AnimationStats stats;
    FrameParams frame;
    std::vector<float> positions(static_cast<size_t>(rig.mesh.vertexCount()) * 3);
    for (int k = 0; k < featureFrames.frameCount(); ++k) {
        const auto t0 = Clock::now();
        if (auto solved = solver.solve(featureFrames.positions[k], frame); !solved) return prefixed(solved.error(), "frame " + std::to_string(k) + ": ");
        const auto t1 = Clock::now();
        if (auto done = evaluator.evaluate(frame, positions.data(), nullptr); !done) return prefixed(done.error(), "frame " + std::to_string(k) + ": ");
        const auto t2 = Clock::now();
        stats.prepareSeconds += std::chrono::duration<double>(t1 - t0).count();
        stats.evaluateSeconds += std::chrono::duration<double>(t2 - t1).count();
        ImplausibleFrame furthest{k, 0, 0.0};
        for (size_t i = 0; i < positions.size(); i += 3) {
            const float* rest = &rig.tables.restPositions[i];
            const double d = std::hypot(double(positions[i] - rest[0]), double(positions[i + 1] - rest[1]), double(positions[i + 2] - rest[2]));
            if (d > furthest.displacement) furthest.vertex = static_cast<int>(i / 3), furthest.displacement = d;
        }
        stats.maxDisplacement = std::max(stats.maxDisplacement, furthest.displacement);
        if (furthest.displacement > limits.maxDisplacement) {
            if (limits.strict)
                return makeOptionError(ErrorCode::InvalidInput, "strict",
                                       "frame " + std::to_string(k) + ": vertex " + std::to_string(furthest.vertex) + " moved " +
                                           std::to_string(furthest.displacement) + ", more than the plausible " + std::to_string(limits.maxDisplacement) +
                                           " (strict: implausible frames are errors)");
            stats.implausible.push_back(furthest);
        }
        sink(positions);
        if (!frame.weights.empty()) stats.weights.push_back(frame.weights);
        ++stats.frames;
        if (progress) progress(stats.frames, featureFrames.frameCount());
    }
    return stats;
}

bool hasExtension(const std::string& path, const std::string& extension) {
    if (path.size() < extension.size()) return false;
    for (size_t i = 0; i < extension.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(path[path.size() - extension.size() + i])) != extension[i]) return false;
    return true;
}

Result<AnimationStats> writeAnimation(FrameSolver& solver, Evaluator& evaluator, const FeatureFrames& featureFrames, const std::string& path,
                                      const Progress& progress, const PlausibilityLimits& limits, const GltfExportOptions& gltf) {
    const RigRuntime& rig = solver.rig();
    const auto evaluateInto = [&](const FrameSink& sink) { return evaluateAnimation(solver, evaluator, featureFrames, sink, progress, limits); };
    // A point cache (PC2, MDD) streams frame by frame and appears on finish().
    const auto streamInto = [&](auto writer) -> Result<AnimationStats> {
        if (!writer) return writer.error();
        auto stats = evaluateInto([&](const std::vector<float>& p) { writer->write(p.data()); });
        if (!stats) return stats.error();
        if (auto done = writer->finish(); !done) return done.error();
        return stats;
    };
    const int vertices = rig.mesh.vertexCount(), frames = featureFrames.frameCount();
    if (hasExtension(path, ".pc2")) return streamInto(PointCacheWriter::open(path, vertices, frames));
    if (hasExtension(path, ".mdd")) return streamInto(MddWriter::open(path, vertices, frames, gltf.rateHz));
    if (hasExtension(path, ".glb")) {
        std::vector<std::vector<float>> all;
        auto stats = evaluateInto([&](const std::vector<float>& p) { all.push_back(p); });
        if (!stats) return stats.error();
        GltfExportReport report;
        auto bytes = usesBlendshapes(solver.options().method)
                         ? formatGlbWithBlendshapes(rig.mesh, all, rig.tables.blendshapes, rig.blendshapes.names, stats->weights, gltf, path, &report)
                         : formatGlb(rig.mesh, all, gltf, path, &report);
        if (!bytes) return bytes.error();
        if (auto written = writeFileAtomically(path, *bytes); !written) return written.error();
        stats->gltf = report;
        return stats;
    }
    auto writer = ObjSequenceWriter::open(path, rig.mesh.triangles);
    if (!writer) return writer.error();
    Result<void> written;
    auto stats = evaluateInto([&](const std::vector<float>& p) {
        if (written) written = writer->write(p.data(), vertices);
    });
    if (!stats) return stats.error();
    if (!written) return written.error();
    if (auto done = writer->finish(); !done) return done.error();
    return stats;
}

}  // namespace fd
