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
#include <facedrive/standalone/gpu_benchmarks.h>
#include <facedrive/standalone/standalone_device.h>
#include <facedrive/toolkit/demo_face.h>
#include "bench_faces.h"
#include "commands.h"
#include "deformation_options.h"
#include "frame_work.h"
#include "json_text.h"
#include "machine_rates.h"
#include "rig_input.h"

namespace fd::cli {
namespace {

struct BenchArgs {
    std::string backend = "all";
    std::string vertices = "10000,100000";
    std::string features = "60";
    std::string method = "hybrid";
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
    if (!args.rig.empty()) {
        auto rig = loadRigInput(args.rig, args.mesh, DeformationArgs{}, {method});
        if (!rig) return reportError(rig.error());
        rigs.emplace_back(args.rig, std::move(*rig));
    } else {
        for (int target : *sizes)
            for (int n : *counts) {
                const toolkit::DemoFace face = toolkit::makeDemoFaceOfSize(target);
                auto rig = Rig::build(face.mesh, toolkit::spreadFeatures(face.mesh, n), rigOptionsFrom(DeformationArgs{}, {method}));
                if (!rig) return reportError(rig.error());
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
    if (!args.json) {
        std::printf("precompute (s): %-28s %9s %8s %11s %10s %8s %8s %10s %8s\n", "mesh", "vertices", "features", "mesh checks", "geodesics", "PBW", "RBF",
                    "biharmonic", "tables");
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
            std::printf("                %-28s %9d %8d %11.3f %10.3f %8.3f %8.4f %10.3f %8.3f%s\n", label.substr(0, 28).c_str(), rig.mesh.vertexCount(),
                        rig.featureCount(), checks, t.geodesics, t.pbw, t.rbf, t.biharmonic, t.tables, valid ? "" : " (mesh checks fail)");
        }
        std::printf("\n%-7s %-52s %-7s %9s %8s %8s %12s %12s %12s %14s\n", "backend", "device", "method", "vertices", "features", "threads", "frame_ms_med",
                    "frame_ms_p95", "device_ms", "Mvertices/s");
    }
    for (const auto& [label, loaded] : rigs) {
        const RigRuntime* rig = &loaded.runtime;
        const int n = rig->featureCount();
        std::vector<FrameParams> frames;
        std::srand(1);
        const double scale = 0.02 * boundingBoxDiagonal(rig->mesh.vertices);
        for (int k = 0; k < args.frames; ++k) frames.push_back(*prepareFrame(*rig, rig->featureRest + scale * Eigen::MatrixX3d::Random(n, 3), method, 0.5));
        const int nv = rig->mesh.vertexCount();
        auto print = [&](const char* backend, const std::string& deviceName, Timing host, double deviceMs) {
            const double rate = nv / (host.median * 1e-3) * 1e-6;
            // The CPU roofline: achieved rates of the counted work against the measured machine.
            const FrameWork work = frameWork(rig->tables, method, n, !args.noNormals);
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
                    "\"frame_ms_median\":%.4f,\"frame_ms_p95\":%.4f%s,\"vertices_per_second\":%.0f,\"rig_load_s\":%.3f%s}\n",
                    backend, jsonString(deviceName).c_str(), methodName(method), nv, n, threads, args.frames, host.median, host.p95,
                    deviceMs >= 0 ? (",\"device_ms_median\":" + std::to_string(deviceMs)).c_str() : "", rate * 1e6, loaded.loadSeconds, fractions);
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
    if (!args.json && !roofline.empty()) {
        std::printf("\nCPU roofline (work counted from the loops, host/cli/frame_work.h; %% of the machine's measured rates):\n");
        for (const auto& line : roofline) std::printf("%s\n", line.c_str());
    }
    return 0;
}

}  // namespace

Command addBenchCommand(CLI::App& parent) {
    auto a = std::make_shared<BenchArgs>();
    CLI::App* app = parent.add_subcommand("bench", "Per-frame timings, CPU against Vulkan, on procedural faces of the requested sizes");
    app->add_option("--backend", a->backend, "cpu, vulkan or all")->check(CLI::IsMember({"cpu", "vulkan", "all"}))->capture_default_str();
    app->add_option("--vertices", a->vertices, "Approximate mesh sizes, comma-separated")->capture_default_str();
    app->add_option("--features", a->features, "Feature counts, comma-separated")->capture_default_str();
    app->add_option("--method", a->method, "hybrid, pbw, rbf, grbf or biharmonic")->check(CLI::IsMember(methodNames()))->capture_default_str();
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
