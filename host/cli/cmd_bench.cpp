// `facedrive bench`: per-frame evaluation time, CPU against Vulkan, over mesh sizes.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <omp.h>

#include <facedrive/core/quoted_text.h>
#include <facedrive/core/text_parse.h>
#include <facedrive/mesh/mesh_check.h>
#include <facedrive/mesh/mesh_topology.h>
#include <facedrive/runtime/cpu_evaluator.h>
#include <facedrive/runtime/frame_solver.h>
#include <facedrive/standalone/gpu_benchmarks.h>
#include <facedrive/standalone/standalone_device.h>
#include <facedrive/toolkit/demo_basis.h>
#include <facedrive/toolkit/demo_face.h>
#include <facedrive/toolkit/motion_difference.h>
#include <facedrive/toolkit/peak_memory.h>
#include "bench_faces.h"
#include "commands.h"
#include "deformation_options.h"
#include "frame_work.h"
#include "json_text.h"
#include "machine_rates.h"
#include "precompute_progress.h"
#include "rig_input.h"

namespace fd::cli {
namespace {

/// `"precompute_s":{...},` of a rig whose precompute ran, else nothing.
std::string precomputeJson(const std::optional<RigTimings>& t) {
    if (!t) return "";
    char text[400];
    std::snprintf(
        text, sizeof text,
        "\"solved_points\":%d,\"precompute_s\":{\"coarsen\":%.3f,\"geodesics\":%.3f,\"pbw\":%.3f,\"rbf\":%.4f,\"biharmonic\":%.3f,\"biharmonic_assemble\":%.3f,"
        "\"biharmonic_factorise\":%.3f,\"biharmonic_solve\":%.3f,\"tables\":%.3f},",
        t->solvedPoints, t->coarsen, t->geodesics, t->pbw, t->rbf, t->biharmonic, t->biharmonicParts.assemble, t->biharmonicParts.factorise,
        t->biharmonicParts.solve, t->tables);
    return text;
}

/// Feature targets of 8 frames: `scale` (2% of the face's size) of independent random
/// displacements per feature, or of smooth random fields over the face (three plane waves
/// per axis, a third of its size long), as a face moves.
std::vector<Eigen::MatrixX3d> benchTargets(const Eigen::MatrixX3d& rest, double diagonal, bool smooth) {
    std::srand(7);
    const double scale = 0.02 * diagonal, wavenumber = 2 * 3.14159265358979 / (diagonal / 3);
    std::vector<Eigen::MatrixX3d> targets;
    for (int k = 0; k < 8; ++k) {
        if (!smooth) {
            targets.push_back(rest + scale * Eigen::MatrixX3d::Random(rest.rows(), 3));
            continue;
        }
        Eigen::MatrixX3d moved = rest;
        for (int axis = 0; axis < 3; ++axis)
            for (int wave = 0; wave < 3; ++wave) {
                const Eigen::Vector3d direction = Eigen::Vector3d::Random().normalized() * wavenumber;
                const double amplitude = scale * Eigen::Vector2d::Random()(0) / 3, phase = 3.14159265358979 * Eigen::Vector2d::Random()(0);
                for (Eigen::Index i = 0; i < rest.rows(); ++i) moved(i, axis) += amplitude * std::sin(rest.row(i).dot(direction) + phase);
            }
        targets.push_back(moved);
    }
    return targets;
}

/// --against-full: the face's motion from `rig` against a rig of the same face solved at
/// full resolution, on benchTargets of both kinds. One line of text, or of JSON.
std::string compareWithFull(const Mesh& mesh, const Rig& rig, PrecomputeSettings settings, DeformationMethod method, bool json) {
    settings.coarseVertices = 0;
    auto full = Rig::build(mesh, rig.runtime.features, rigOptions(settings, {method, DeformationMethod::Hybrid, DeformationMethod::Pbw}));
    if (!full) return "against the full solve: " + full.error().message;
    const double diagonal = boundingBoxDiagonal(mesh.vertices);
    std::string text;
    for (bool smooth : {false, true}) {
        const std::vector<Eigen::MatrixX3d> targets = benchTargets(full->runtime.featureRest, diagonal, smooth);
        const auto differs = [&](DeformationMethod m) {
            return rig.runtime.supports(m) ? toolkit::motionDifference(rig.runtime, full->runtime, targets, m) : -1.0;
        };
        char part[240];
        std::snprintf(
            part, sizeof part,
            json ? "%s\"%s\":{\"biharmonic\":%.5f,\"hybrid\":%.5f,\"pbw\":%.5f,\"grbf\":%.5f}" : "%s%s: biharmonic %.5f, hybrid %.5f, pbw %.5f, grbf %.5f",
            smooth ? (json ? "," : "; ") : "", smooth ? (json ? "smooth" : "smooth fields") : (json ? "random" : "random displacements"),
            differs(DeformationMethod::Biharmonic), differs(DeformationMethod::Hybrid), differs(DeformationMethod::Pbw), differs(DeformationMethod::Grbf));
        text += part;
    }
    char head[200];
    if (json)
        std::snprintf(head, sizeof head, "{\"against_full\":{\"vertices\":%d,\"solved_points\":%d,\"full_precompute_s\":%.3f,", rig.runtime.mesh.vertexCount(),
                      rig.timings.solvedPoints, full->timings.total());
    else
        std::snprintf(head, sizeof head, "against the full solve of %d points (precompute %.1f s), solved on %d: the face's motion differs by (",
                      rig.runtime.mesh.vertexCount(), full->timings.total(), rig.timings.solvedPoints);
    return head + text + (json ? "}}" : ") (docs/MULTILEVEL.md; -1: not built)");
}

struct BenchArgs {
    std::string backend = "all";
    std::string vertices = "10000,100000";
    std::string features = "60";
    std::string method = methodName(kDefaultMethod);  // as animate's, on a rig without blendshapes
    int shapes = 52;                                  // the procedural basis of the blendshape methods
    int coarseVertices = kDefaultCoarseVertices;
    bool againstFull = false;  // the simplified solve measured against the full one
    int frames = 50;
    int threads = 0;  // 0: OpenMP's default
    bool noNormals = false;
    bool compactTables = false;
    std::string rig, mesh;  // bench a real rig instead of procedural faces
    bool json = false;
    std::string faces;  // many faces per frame (bench_faces.h)
};

struct Timing {
    double median = 0, p95 = 0;
};

Timing summarize(std::vector<double> ms) {
    std::sort(ms.begin(), ms.end());
    return {ms[ms.size() / 2], ms[std::min(ms.size() - 1, ms.size() * 95 / 100)]};
}

Result<std::vector<int>> parseList(const std::string& text, const char* option) {
    std::vector<int> values;
    for (auto field : splitFields(text, ',')) {
        int v = 0;
        if (!parseInt(trim(field), v) || v <= 0)
            return makeError(ErrorCode::InvalidInput, std::string(option) + ": " + quote(field) + " is not a positive integer");
        values.push_back(v);
    }
    return values;
}

struct SolvedFrames {
    std::vector<FrameParams> frames;
    std::string line;  // the solve's timings
};

/// Frames of a blendshape method, as a take at 60 Hz: features moved by the rig's own
/// shapes, each weight a wave of its own (0.2 to 1 Hz, at 0 half the time), and noise;
/// solved back in order (each frame warm-started from the last) by each solver, timed.
/// The frames are the active-set solver's.
Result<SolvedFrames> blendshapeFrames(const RigRuntime& rig, DeformationMethod method, int count, double noise) {
    if (rig.blendshapes.empty()) return makeError(ErrorCode::InvalidInput, "--method " + std::string(methodName(method)) + ": the rig has no blendshapes");
    const BlendshapeBasis& basis = rig.blendshapes;
    const int n = rig.featureCount(), k = basis.shapeCount();
    std::vector<Eigen::MatrixX3d> targets;
    const Eigen::ArrayXd hz = 0.6 + 0.4 * Eigen::ArrayXd::Random(k), phase = 3.2 * Eigen::ArrayXd::Random(k);
    for (int f = 0; f < count; ++f) {
        const Eigen::VectorXd w = (2 * M_PI * hz * (f / 60.0) + phase).sin().cwiseMax(0.0).matrix();
        const Eigen::VectorXd motion = basis.featureDeltas * w;
        Eigen::MatrixX3d t = rig.featureRest + 0.05 * noise * Eigen::MatrixX3d::Random(n, 3);
        for (int i = 0; i < n; ++i) t.row(i) += motion.segment<3>(3 * i).transpose();
        targets.push_back(std::move(t));
    }
    SolvedFrames out;
    std::string timings;
    for (auto solver : {BlendshapeSolveOptions::Solver::ActiveSet, BlendshapeSolveOptions::Solver::ProjectedGaussSeidel}) {
        FrameSolveOptions options;
        options.method = method;
        options.blendshapes.solver = solver;
        FrameSolver solve(rig, options);
        FrameParams frame;
        std::vector<double> us;
        double active = 0, iterations = 0;
        for (int pass = 0; pass < 2; ++pass)  // the first pass sizes the buffers
            for (const Eigen::MatrixX3d& t : targets) {
                const auto t0 = std::chrono::steady_clock::now();
                if (auto solved = solve.solve(t, frame); !solved) return solved.error();
                if (pass == 0) continue;
                us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
                active += std::count_if(frame.weights.begin(), frame.weights.end(), [](float w) { return w != 0.0f; }) / double(count);
                iterations += solve.lastIterations() / double(count);
                if (solver == BlendshapeSolveOptions::Solver::ActiveSet) out.frames.push_back(frame);
            }
        char text[160];
        std::snprintf(text, sizeof text, "%s%s %.1f us median, %.1f us p95 (%.1f iterations, %.1f shapes on)", timings.empty() ? "" : "; ",
                      solver == BlendshapeSolveOptions::Solver::ActiveSet ? "active set" : "projected Gauss-Seidel", summarize(us).median, summarize(us).p95,
                      iterations, active);
        timings += text;
    }
    const BlendshapeTable& table = rig.tables.blendshapes;
    // Deltas in 16 bits would halve the blend's memory traffic; what they would cost, at
    // worst (every weight 1, every rounding the same way): half floats, and a 16-bit
    // fixed point scaled to each entry's largest delta.
    std::vector<double> halfError(3 * static_cast<size_t>(rig.mesh.vertexCount()) + 3 * kBlendshapeBlock), fixedError(halfError.size());
    for (size_t b = 0; b + 1 < table.blockStart.size(); ++b)
        for (uint32_t e = table.blockStart[b]; e < table.blockStart[b + 1]; ++e) {
            float largest = 0;
            for (int i = 0; i < 3 * kBlendshapeBlock; ++i) largest = std::max(largest, std::abs(table.entryDelta[e * 3 * kBlendshapeBlock + i]));
            const double step = largest / 32767.0;
            for (int lane = 0; lane < kBlendshapeBlock; ++lane)
                for (int c = 0; c < 3; ++c) {
                    const float d = table.entryDelta[blendDeltaIndex(e, lane, c)];
                    halfError[3 * (b * kBlendshapeBlock + lane) + c] += std::abs(static_cast<float>(static_cast<_Float16>(d)) - d);
                    fixedError[3 * (b * kBlendshapeBlock + lane) + c] += step > 0 ? std::abs(std::round(d / step) * step - d) : 0.0;
                }
        }
    const double diagonal = boundingBoxDiagonal(rig.mesh.vertices);
    auto worst = [&](const std::vector<double>& error) {
        double most = 0;
        for (size_t v = 0; 3 * v < error.size(); ++v) most = std::max(most, std::hypot(error[3 * v], error[3 * v + 1], error[3 * v + 2]));
        return most / diagonal;
    };
    char deltas[160];
    std::snprintf(deltas, sizeof deltas, "; 16-bit deltas would err by at most %.2g (half floats), %.2g (fixed point per entry) of the size", worst(halfError),
                  worst(fixedError));
    timings += deltas;
    char head[160];
    std::snprintf(head, sizeof head, "%-17s %9d vertices %4d features %4d shapes (table entries in %.0f%% of blocks x shapes): ", methodName(method),
                  rig.mesh.vertexCount(), n, k, 100.0 * table.entryCount() / (k * (table.blockStart.size() - 1.0)));
    out.line = head + timings;
    return out;
}

int runBench(const BenchArgs& args) {
    if (!args.faces.empty()) {
        FacesBenchArgs faces;
        faces.faces = args.faces;
        int vertices = 0;
        if (!parseInt(args.vertices, vertices) || vertices <= 0)
            return reportError(makeError(ErrorCode::InvalidInput, "--faces takes one --vertices count (the size of every face), not " + quote(args.vertices)));
        faces.vertices = vertices;
        if (!parseInt(args.features, faces.features) || faces.features <= 1)
            return reportError(makeError(ErrorCode::InvalidInput, "--faces takes one --features count, not " + quote(args.features)));
        faces.method = args.method, faces.backend = args.backend, faces.frames = args.frames;
        faces.normals = !args.noNormals, faces.json = args.json;
        if (args.threads > 0) omp_set_num_threads(args.threads);
        return runFacesBench(faces);
    }
    auto sizes = parseList(args.vertices, "--vertices");
    if (!sizes) return reportError(sizes.error());
    auto counts = parseList(args.features, "--features");
    if (!counts) return reportError(counts.error());
    const DeformationMethod method = *parseMethod(args.method);
    std::unique_ptr<standalone::StandaloneDevice> device;
    if (args.backend != "cpu") {
        auto created = standalone::StandaloneDevice::create();
        if (!created) return reportError(created.error());
        device = std::move(*created);
    }
    if (args.threads > 0) omp_set_num_threads(args.threads);
    const int threads = omp_get_max_threads();
    std::vector<std::pair<std::string, LoadedRig>> rigs;  // (label, rig) per configuration
    std::vector<std::string> comparisons;                 // --against-full, per configuration
    if (!args.rig.empty()) {
        auto rig = loadRigInput(args.rig, args.mesh, DeformationArgs{}, {method});
        if (!rig) return reportError(rig.error());
        rigs.emplace_back(args.rig, std::move(*rig));
    } else {
        for (int target : *sizes)
            for (int n : *counts) {
                const toolkit::DemoFace face = toolkit::makeDemoFaceOfSize(target);
                // Shapes as local as a face's own: on the Face Cap head a shape's table has
                // entries in 30% of the blocks; bumps of radius 0.1 give about as many.
                const BlendshapeSet basis = toolkit::makeDemoBasis(face.mesh, args.shapes, 0.1);
                PrecomputeSettings settings;
                settings.coarseVertices = args.coarseVertices;
                if (auto checked = checkPrecomputeSettings(settings); !checked) return reportError(checked.error());
                RigOptions options = rigOptions(settings, {method});
                options.progress = terminalProgress();
                auto rig = Rig::build(face.mesh, toolkit::spreadFeatures(face.mesh, n), options, usesBlendshapes(method) ? &basis : nullptr);
                if (!rig) return reportError(rig.error());
                if (args.againstFull) comparisons.push_back(compareWithFull(face.mesh, *rig, settings, method, args.json));
                rigs.emplace_back("procedural face", LoadedRig{{}, std::move(rig->runtime), rig->timings, std::nullopt, rig->timings.total()});
            }
    }
    if (args.compactTables)
        for (auto& [label, loaded] : rigs)
            if (auto compacted = compactBiharmonicTables(loaded.runtime.tables); !compacted) return reportError(compacted.error());
    const MachineRates machine = measureMachineRates(threads);
    if (!args.json)
        std::printf("machine (measured now, %d threads, %s): %.1f GFLOP/s FMA, %.2f Gsqrt/s, %.1f GB/s memory (triad)\n\n", threads, machine.vectors.c_str(),
                    machine.gflops, machine.gsqrtPerSecond, machine.memoryGBps);
    std::vector<std::string> roofline;  // one line per CPU configuration, printed after the table
    std::vector<std::string> solves;    // the blendshape methods' solve, one line per configuration
    if (!args.json) {
        std::printf("precompute (s): %-28s %9s %8s %11s %9s %9s %10s %8s %8s %10s %26s %8s\n", "mesh", "vertices", "features", "mesh checks", "solved on",
                    "coarsen", "geodesics", "PBW", "RBF", "biharmonic", "(assemble factorise solve)", "tables");
        for (const auto& [label, loaded] : rigs) {
            const RigRuntime& rig = loaded.runtime;
            if (!loaded.precompute) {
                std::printf("                %-28s %9d %8d baked: loaded in %.1f ms\n", label.substr(0, 28).c_str(), rig.mesh.vertexCount(), rig.featureCount(),
                            1e3 * loaded.loadSeconds);
                continue;
            }
            // The checks every mesh file gets on loading (loadMesh), timed on the same mesh.
            const auto t0 = std::chrono::steady_clock::now();
            const bool valid = checkMesh(rig.mesh).ok();
            const double checks = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            const RigTimings& t = *loaded.precompute;
            const BiharmonicTimings& b = t.biharmonicParts;
            std::printf("                %-28s %9d %8d %11.3f %9d %9.3f %10.3f %8.3f %8.4f %10.3f  (%8.3f %9.3f %5.3f) %8.3f%s\n", label.substr(0, 28).c_str(),
                        rig.mesh.vertexCount(), rig.featureCount(), checks, t.solvedPoints, t.coarsen, t.geodesics, t.pbw, t.rbf, t.biharmonic, b.assemble,
                        b.factorise, b.solve, t.tables, valid ? "" : " (mesh checks fail)");
        }
        std::printf("peak memory so far: %.0f MB\n", toolkit::peakResidentMb());
        for (const std::string& line : comparisons) std::printf("%s\n", line.c_str());
        std::printf("\n%-7s %-52s %-7s %9s %8s %8s %12s %12s %12s %14s\n", "backend", "device", "method", "vertices", "features", "threads", "frame_ms_med",
                    "frame_ms_p95", "device_ms", "Mvertices/s");
    }
    for (const auto& [label, loaded] : rigs) {
        const RigRuntime* rig = &loaded.runtime;
        const int n = rig->featureCount();
        std::vector<FrameParams> frames;
        std::srand(1);
        const double scale = 0.02 * boundingBoxDiagonal(rig->mesh.vertices);
        if (usesBlendshapes(method)) {
            auto solved = blendshapeFrames(*rig, method, args.frames, scale);
            if (!solved) return reportError(solved.error());
            frames = std::move(solved->frames);
            solves.push_back(solved->line);
        } else {
            for (int k = 0; k < args.frames; ++k) frames.push_back(*prepareFrame(*rig, rig->featureRest + scale * Eigen::MatrixX3d::Random(n, 3), method, 0.5));
        }
        double blendEntries = 0;  // per frame, on average: the table entries of shapes with a weight
        for (const FrameParams& f : frames)
            for (uint32_t shape : rig->tables.blendshapes.entryShape) blendEntries += f.weights[shape] != 0.0f ? 1.0 / frames.size() : 0.0;
        const int nv = rig->mesh.vertexCount();
        auto print = [&](const char* backend, const std::string& deviceName, Timing host, double deviceMs) {
            const double rate = nv / (host.median * 1e-3) * 1e-6;
            // The CPU roofline: achieved rates of the counted work against the measured machine.
            const FrameWork work = frameWork(rig->tables, method, n, !args.noNormals, blendEntries);
            const double perSecond = 1e3 / host.median;
            const double gflops = work.flops * perSecond * 1e-9, gsqrt = work.sqrts * perSecond * 1e-9, gbytes = work.bytes * perSecond * 1e-9;
            char fractions[256] = "";
            if (backend == std::string("cpu")) {
                std::snprintf(
                    fractions, sizeof fractions,
                    ",\"gflops\":%.2f,\"fma_fraction\":%.3f,\"gsqrt_per_s\":%.3f,\"sqrt_fraction\":%.3f,\"gbytes_per_s\":%.2f,\"memory_fraction\":%.3f", gflops,
                    gflops / machine.gflops, gsqrt, gsqrt / machine.gsqrtPerSecond, gbytes, gbytes / machine.memoryGBps);
                char line[256];
                std::snprintf(line, sizeof line, "%-10s %9d %8d | %7.1f GFLOP/s %5.1f%% | %6.2f Gsqrt/s %5.1f%% | %6.1f GB/s %5.1f%%", methodName(method), nv,
                              n, gflops, 100 * gflops / machine.gflops, gsqrt, 100 * gsqrt / machine.gsqrtPerSecond, gbytes, 100 * gbytes / machine.memoryGBps);
                roofline.emplace_back(line);
            }
            if (args.json)
                std::printf(
                    "{\"backend\":\"%s\",\"device\":%s,\"method\":\"%s\",\"vertices\":%d,\"features\":%d,\"threads\":%d,\"frames\":%d,"
                    "\"frame_ms_median\":%.4f,\"frame_ms_p95\":%.4f%s,\"vertices_per_second\":%.0f,\"rig_load_s\":%.3f%s,%s\"peak_rss_mb\":%.0f}\n",
                    backend, jsonString(deviceName).c_str(), methodName(method), nv, n, threads, args.frames, host.median, host.p95,
                    deviceMs >= 0 ? (",\"device_ms_median\":" + std::to_string(deviceMs)).c_str() : "", rate * 1e6, loaded.loadSeconds, fractions,
                    precomputeJson(loaded.precompute).c_str(), toolkit::peakResidentMb());
            else
                std::printf("%-7s %-52s %-7s %9d %8d %8d %12.3f %12.3f %12s %14.1f\n", backend, deviceName.c_str(), methodName(method), nv, n, threads,
                            host.median, host.p95, deviceMs >= 0 ? std::to_string(deviceMs).substr(0, 8).c_str() : "-", rate);
            std::fflush(stdout);
        };
        if (args.backend != "vulkan") {
            std::vector<float> positions(3 * static_cast<size_t>(nv)), normals(positions.size());
            std::vector<double> ms;
            for (int k = 0; k < args.frames + 3; ++k) {
                const auto t0 = std::chrono::steady_clock::now();
                evaluateOnCpu(rig->tables, frames[k % frames.size()], positions.data(), args.noNormals ? nullptr : normals.data());
                if (k >= 3) ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
            }
            print("cpu", "cpu (" + std::to_string(threads) + " threads)", summarize(ms), -1);
        }
        if (device) {
            auto t = standalone::benchmarkGpuRig(*device, rig->tables, frames, !args.noNormals, args.frames, 3);
            if (!t) return reportError(t.error());
            print("vulkan",
                  device->deviceName() + (device->isCpu() ? " [CPU]" : "") + " wg " + std::to_string(t->shape.workgroupSize) + "x" +
                      std::to_string(t->shape.verticesPerInvocation),
                  summarize(t->host), summarize(t->device).median);
        }
    }
    if (!args.json && !solves.empty()) {
        std::printf("\nFrame solve of the blendshape methods (the weights from the features, then the residual there), per solver:\n");
        for (const auto& line : solves) std::printf("%s\n", line.c_str());
    }
    if (!args.json && !roofline.empty()) {
        std::printf("\nCPU roofline (work counted from the loops, host/cli/frame_work.h; %% of the machine's measured rates):\n");
        for (const auto& line : roofline) std::printf("%s\n", line.c_str());
    }
    if (args.json)
        for (const std::string& line : comparisons) std::printf("%s\n", line.c_str());
    return 0;
}

}  // namespace

Command addBenchCommand(CLI::App& parent) {
    auto a = std::make_shared<BenchArgs>();
    CLI::App* app = parent.add_subcommand("bench", "Per-frame timings, CPU against Vulkan, on procedural faces of the requested sizes");
    app->add_option("--backend", a->backend, "cpu, vulkan or all")->check(CLI::IsMember({"cpu", "vulkan", "all"}))->capture_default_str();
    app->add_option("--vertices", a->vertices, "Approximate mesh sizes, comma-separated")->capture_default_str();
    app->add_option("--features", a->features, "Feature counts, comma-separated")->capture_default_str();
    app->add_option("--method", a->method, "hybrid, pbw, rbf, grbf, biharmonic, blendshapes or blendshapes-only")
        ->check(CLI::IsMember(methodNames()))
        ->capture_default_str();
    app->add_option("--shapes", a->shapes, "Blendshapes of the procedural faces' basis (the blendshape methods)")
        ->check(CLI::Range(1, 2048))
        ->capture_default_str();
    app->add_option("--coarse-vertices", a->coarseVertices,
                    "Solve geodesics and biharmonic weights of larger faces on a simplified copy of this many vertices (0: always at full resolution)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    app->add_flag("--against-full", a->againstFull,
                  "Also run the precompute at full resolution and say how far the simplified copy's faces move from its (docs/MULTILEVEL.md)");
    app->add_option("--frames", a->frames, "Timed frames per configuration (after 3 warm-up frames)")->check(CLI::Range(1, 100000))->capture_default_str();
    app->add_option("--threads", a->threads, "CPU threads (default: OpenMP's, the core count)")->check(CLI::PositiveNumber);
    addRigInputOptions(app, a->rig, a->mesh, /*optional=*/true);
    app->add_flag("--no-normals", a->noNormals, "Positions only (default: positions and normals, as a renderer needs)");
    app->add_flag("--compact-tables", a->compactTables, "biharmonic: 16-bit weights and indices (64 bytes per vertex instead of 128)");
    app->add_flag("--json", a->json, "One JSON object per configuration and line");
    app->add_option("--faces", a->faces, "Face counts, comma-separated: that many faces of --vertices each per frame, batched against recorded one by one")
        ->excludes("--rig");
    return {app, [a] { return runBench(*a); }};
}

}  // namespace fd::cli
