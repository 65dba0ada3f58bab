// `facedrive bench --faces N`: N procedural faces (one rig, each face its own device tables,
// frame parameters and motion) per frame. CPU: each face evaluated on its own against the
// batch (fd::evaluateBatchOnCpu), beside one face alone for the per-vertex rate. Vulkan
// (facedrive/standalone/gpu_benchmarks.h): faces recorded one by one (GpuRig::record, each its own tables)
// against one GpuBatch (the faces sharing one set of tables), each with the time it took to create
// the N faces on the device and where it went.
#include "bench_faces.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <omp.h>

#include <facedrive/core/text_parse.h>
#include <facedrive/mesh/mesh_topology.h>
#include <facedrive/runtime/cpu_evaluator.h>
#include <facedrive/standalone/gpu_benchmarks.h>
#include <facedrive/standalone/standalone_device.h>
#include <facedrive/toolkit/demo_face.h>
#include "commands.h"
#include "deformation_options.h"
#include "json_text.h"

namespace fd::cli {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }
double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[v.size() / 2];
}

/// One timed row.
struct Row {
    std::string backend, device, mode;
    int faces = 0;
    double createMs = -1, frameMs = 0, prepareMs = 0, deviceMs = -1;
    double evaluatorMs = 0, facesMs = 0, batchMs = 0, uploadMs = 0;  // where createMs went (Vulkan)
};

/// Per face and frame, the feature positions: the rest moved at random.
struct Motion {
    std::vector<std::vector<Eigen::MatrixX3d>> targets;  // [frame][face]
    Motion(const RigRuntime& rig, int faces, int frames) : targets(frames) {
        std::srand(1);
        const double scale = 0.02 * boundingBoxDiagonal(rig.mesh.vertices);
        for (auto& frame : targets)
            for (int f = 0; f < faces; ++f) frame.push_back(rig.featureRest + scale * Eigen::MatrixX3d::Random(rig.featureCount(), 3));
    }
    std::vector<FrameRequest> requests(const RigRuntime& rig, int frame, DeformationMethod method) const {
        std::vector<FrameRequest> r;
        for (const auto& t : targets[frame]) r.push_back({&rig, &t, method, 0.5});
        return r;
    }
};

constexpr int kWarmup = 3;

Result<std::vector<Row>> benchCpu(const RigRuntime& rig, int faces, const Motion& motion, DeformationMethod method, bool normals) {
    const size_t nv = static_cast<size_t>(rig.mesh.vertexCount());
    std::vector<std::vector<float>> positions(faces, std::vector<float>(3 * nv)), normalOut(faces, std::vector<float>(3 * nv));
    std::vector<FrameParams> frames;
    std::vector<Row> rows;
    const std::string device = "cpu (" + std::to_string(omp_get_max_threads()) + " threads)";
    for (const char* mode : {"single", "separate", "batched"}) {
        const bool single = mode == std::string("single");
        std::vector<double> total, prepare;
        for (int k = 0; k < static_cast<int>(motion.targets.size()) + kWarmup; ++k) {
            const int frame = k % static_cast<int>(motion.targets.size());
            const auto t0 = Clock::now();
            std::vector<FrameRequest> requests = motion.requests(rig, frame, method);
            if (single) requests.resize(1);
            if (auto ok = prepareFrames(requests, frames); !ok) return ok.error();
            const double prepared = msSince(t0);
            if (mode == std::string("batched")) {
                std::vector<CpuBatchFace> batch;
                for (int f = 0; f < faces; ++f) batch.push_back({&rig.tables, &frames[f], positions[f].data(), normals ? normalOut[f].data() : nullptr});
                evaluateBatchOnCpu(batch);
            } else {
                for (size_t f = 0; f < frames.size(); ++f) evaluateOnCpu(rig.tables, frames[f], positions[f].data(), normals ? normalOut[f].data() : nullptr);
            }
            if (k < kWarmup) continue;
            total.push_back(msSince(t0));
            prepare.push_back(prepared);
        }
        rows.push_back({"cpu", device, mode, single ? 1 : faces, -1, median(total), median(prepare), -1});
    }
    return rows;
}

Result<std::vector<Row>> benchVulkan(standalone::StandaloneDevice& device, const RigRuntime& rig, int faces, const Motion& motion, DeformationMethod method,
                                     bool normals) {
    const std::string name = device.deviceName() + (device.isCpu() ? " [CPU]" : "");
    const int frames = static_cast<int>(motion.targets.size());
    std::vector<Row> rows;
    for (const bool batched : {false, true}) {
        auto t = standalone::benchmarkGpuFaces(
            device, rig, faces, batched, normals, [&](int k) { return motion.requests(rig, k % frames, method); }, frames, kWarmup);
        if (!t) return t.error();
        rows.push_back({"vulkan", name, batched ? "batched" : "separate", faces, t->createMs, median(t->host), median(t->prepare), median(t->device),
                        t->evaluatorMs, t->facesMs, t->batchMs, t->uploadMs});
    }
    return rows;
}

}  // namespace

int runFacesBench(const FacesBenchArgs& args) {
    std::vector<int> counts;
    for (auto field : splitFields(args.faces, ',')) {
        int v = 0;
        if (!parseInt(trim(field), v) || v <= 0 || v > 4096)
            return reportError(makeError(ErrorCode::InvalidInput, "--faces: " + quote(field) + " is not a face count from 1 to 4096"));
        counts.push_back(v);
    }
    const DeformationMethod method = *parseMethod(args.method);
    const toolkit::DemoFace face = toolkit::makeDemoFaceOfSize(args.vertices);
    auto built = Rig::build(face.mesh, toolkit::spreadFeatures(face.mesh, args.features), rigOptions(PrecomputeSettings{}, {method}));
    if (!built) return reportError(built.error());
    const RigRuntime& rig = built->runtime;
    std::unique_ptr<standalone::StandaloneDevice> device;
    if (args.backend != "cpu") {
        auto created = standalone::StandaloneDevice::create();
        if (!created) return reportError(created.error());
        device = std::move(*created);
    }
    if (!args.json)
        std::printf(
            "faces of %d vertices x %d features, %s, %s; per frame: prepare (parallel), update, record, submit, wait\n\n"
            "%-7s %-40s %-9s %6s %10s %10s %10s %10s %12s\n",
            rig.mesh.vertexCount(), rig.featureCount(), methodName(method), args.normals ? "with normals" : "positions only", "backend", "device", "mode",
            "faces", "create_ms", "frame_ms", "prepare_ms", "device_ms", "ns/vertex");
    for (int faces : counts) {
        const Motion motion(rig, faces, args.frames);
        std::vector<Row> rows;
        if (args.backend != "vulkan") {
            auto cpu = benchCpu(rig, faces, motion, method, args.normals);
            if (!cpu) return reportError(cpu.error());
            rows.insert(rows.end(), cpu->begin(), cpu->end());
        }
        if (device) {
            auto gpu = benchVulkan(*device, rig, faces, motion, method, args.normals);
            if (!gpu) return reportError(gpu.error());
            rows.insert(rows.end(), gpu->begin(), gpu->end());
        }
        std::string createParts;
        for (const Row& r : rows) {
            char parts[200];
            std::snprintf(parts, sizeof parts, "evaluator %.1f, faces %.1f, batch %.1f, upload %.1f", r.evaluatorMs, r.facesMs, r.batchMs, r.uploadMs);
            if (r.createMs >= 0) createParts += "  create, " + r.mode + ": " + parts + " ms\n";
            const double perVertex = 1e6 * (r.frameMs - r.prepareMs) / (static_cast<double>(r.faces) * rig.mesh.vertexCount());
            if (args.json)
                std::printf(
                    "{\"backend\":\"%s\",\"device\":%s,\"method\":\"%s\",\"faces\":%d,\"mode\":\"%s\",\"vertices\":%d,\"features\":%d,\"frames\":%d,"
                    "\"frame_ms_median\":%.4f,\"prepare_ms_median\":%.4f%s%s,\"ns_per_vertex\":%.3f}\n",
                    r.backend.c_str(), jsonString(r.device).c_str(), methodName(method), r.faces, r.mode.c_str(), rig.mesh.vertexCount(), rig.featureCount(),
                    args.frames, r.frameMs, r.prepareMs,
                    r.createMs >= 0 ? (",\"create_ms\":" + std::to_string(r.createMs) + ",\"create_evaluator_ms\":" + std::to_string(r.evaluatorMs) +
                                       ",\"create_faces_ms\":" + std::to_string(r.facesMs) + ",\"create_batch_ms\":" + std::to_string(r.batchMs) +
                                       ",\"create_upload_ms\":" + std::to_string(r.uploadMs))
                                          .c_str()
                                    : "",
                    r.deviceMs >= 0 ? (",\"device_ms_median\":" + std::to_string(r.deviceMs)).c_str() : "", perVertex);
            else
                std::printf("%-7s %-40s %-9s %6d %10s %10.3f %10.3f %10s %12.3f\n", r.backend.c_str(), r.device.substr(0, 40).c_str(), r.mode.c_str(), r.faces,
                            r.createMs >= 0 ? std::to_string(r.createMs).substr(0, 8).c_str() : "-", r.frameMs, r.prepareMs,
                            r.deviceMs >= 0 ? std::to_string(r.deviceMs).substr(0, 8).c_str() : "-", perVertex);
            std::fflush(stdout);
        }
        if (!args.json) std::printf("%s", createParts.c_str());
    }
    return 0;
}

}  // namespace fd::cli
