// Soak: many frames through the CPU and the Vulkan evaluator, every method in turn and
// gaps in changing features, printing resident memory as it goes. It must stay flat
// (docs/RELIABILITY.md); it prints numbers and never passes or fails on them.
//   facedrive_soak [FRAMES] [cpu|vulkan|all]      (default 100000 all)
#include <unistd.h>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include <facedrive/core/missing_samples.h>
#include <facedrive/precompute/rig.h>
#include <facedrive/runtime/cpu_evaluator.h>
#include <facedrive/standalone/gpu_evaluator.h>
#include <facedrive/toolkit/demo_face.h>

using namespace fd;

namespace {

double residentMegabytes() {
    long pages = 0, resident = 0;
    std::ifstream("/proc/self/statm") >> pages >> resident;
    return resident * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1 << 20);
}

/// Runs `frames` frames through `evaluator`; returns false on the first error.
bool soak(const char* backend, Evaluator& evaluator, const RigRuntime& rig, const toolkit::DemoFace& face, long frames) {
    const int n = rig.featureCount();
    std::vector<float> positions(3 * static_cast<size_t>(rig.mesh.vertexCount())), normals(positions.size());
    std::printf("%-7s %s\n%-7s %10s %12s %14s\n", backend, evaluator.description().c_str(), "", "frame", "RSS (MB)", "frame (ms)");
    double start = 0;
    const long interval = frames / 10;
    auto last = std::chrono::steady_clock::now();
    for (long k = 0; k < frames; ++k) {
        DeformationMethod method = kAllMethods[k % std::size(kAllMethods)];
        if (!rig.supports(method)) method = kDefaultMethod;  // the blendshape methods: no basis here
        // One frame in seven loses one to three features, from a rotating set of gap patterns.
        Eigen::MatrixX3d positionsNow = rig.featureRest + toolkit::demoFeatureMotion(face, (k % 240) / 239.0);
        if (k % 7 == 0)
            for (int g = 0; g <= static_cast<int>(k / 7 % 3); ++g) positionsNow.row((k / 7 * 5 + 11 * g) % n).setConstant(kMissing);
        auto frame = prepareFrame(rig, positionsNow, method, 0.5);
        if (!frame) return std::fprintf(stderr, "frame %ld: %s\n", k, frame.error().message.c_str()), false;
        if (auto done = evaluator.evaluate(*frame, positions.data(), normals.data()); !done)
            return std::fprintf(stderr, "frame %ld: %s\n", k, done.error().message.c_str()), false;
        if (k == 999) start = residentMegabytes();
        if ((k + 1) % interval == 0) {
            const auto now = std::chrono::steady_clock::now();
            const double ms = std::chrono::duration<double, std::milli>(now - last).count() / interval;
            last = now;
            std::printf("%-7s %10ld %12.1f %14.3f\n", "", k + 1, residentMegabytes(), ms);
            std::fflush(stdout);
        }
    }
    std::printf("%-7s RSS after 1,000 frames %.1f MB, at the end %.1f MB: %+.1f MB over %ld frames\n", backend, start, residentMegabytes(),
                residentMegabytes() - start, frames);
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    const long frames = argc > 1 ? std::atol(argv[1]) : 100000;
    const std::string which = argc > 2 ? argv[2] : "all";
    if (frames < 1000 || (which != "cpu" && which != "vulkan" && which != "all")) {
        std::fprintf(stderr, "usage: facedrive_soak [FRAMES >= 1000] [cpu|vulkan|all]\n");
        return 2;
    }
    const toolkit::DemoFace face = toolkit::makeDemoFace();
    auto built = Rig::build(face.mesh, face.features);
    if (!built) return std::fprintf(stderr, "%s\n", built.error().message.c_str()), 1;
    const RigRuntime* rig = &built->runtime;
    std::printf("soak: %ld frames, demo face (%d vertices, %d features), methods in turn, gaps in 1 frame of 7\n", frames, rig->mesh.vertexCount(),
                rig->featureCount());
    if (which != "vulkan") {
        CpuEvaluator cpu(rig->tables);
        if (!soak("cpu", cpu, *rig, face, frames)) return 1;
    }
    if (which != "cpu") {
        auto device = standalone::StandaloneDevice::create();
        if (!device) return std::fprintf(stderr, "vulkan: %s\n", device.error().message.c_str()), 1;
        auto gpu = standalone::GpuEvaluator::create(**device, rig->tables);
        if (!gpu) return std::fprintf(stderr, "vulkan: %s\n", gpu.error().message.c_str()), 1;
        if (!soak("vulkan", **gpu, *rig, face, frames)) return 1;
    }
    return 0;
}
