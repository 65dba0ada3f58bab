// Bake and load times of a baked rig against the precompute it replaces (docs/BENCHMARKS.md).
// usage: facedrive_bake_bench [VERTICES] [FEATURES] [LOADS]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

#include <unistd.h>

#include <facedrive/core/file_reading.h>
#include <facedrive/precompute/rig.h>
#include <facedrive/runtime/baked_rig.h>
#include <facedrive/runtime/cpu_evaluator.h>
#include <facedrive/runtime/frame_params.h>
#include <facedrive/toolkit/demo_face.h>

using namespace fd;

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point start) { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); }

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
    const int vertices = argc > 1 ? std::atoi(argv[1]) : 100000;
    const int features = argc > 2 ? std::atoi(argv[2]) : 60;
    const int loads = argc > 3 ? std::atoi(argv[3]) : 7;
    if (vertices < 100 || features < 2 || features > kMaxGpuFeatures || loads < 1) {
        std::fprintf(stderr, "usage: facedrive_bake_bench [VERTICES >= 100] [FEATURES 2..%d] [LOADS >= 1]\n", kMaxGpuFeatures);
        return 2;
    }
    const toolkit::DemoFace face = toolkit::makeDemoFaceOfSize(vertices);
    const std::string path = (std::filesystem::temp_directory_path() / ("facedrive_bake_bench_" + std::to_string(::getpid()) + ".fdrig")).string();
    std::printf("procedural face: %d vertices, %d features; %d loads each (median), file in %s\n", face.mesh.vertexCount(), features, loads, path.c_str());
    std::printf("%-10s %14s %9s %10s %9s %11s %10s %10s\n", "method", "precompute_ms", "bake_ms", "file_MB", "load_ms", "load/prec.", "read_ms", "parse_ms");
    for (DeformationMethod method : {kDefaultMethod, DeformationMethod::Hybrid}) {
        RigOptions options;
        options.buildGrbf = false;
        options.buildBiharmonic = method == DeformationMethod::Biharmonic;
        auto t0 = Clock::now();
        auto rig = Rig::build(face.mesh, toolkit::spreadFeatures(face.mesh, features), options);
        if (!rig) return std::fprintf(stderr, "%s\n", rig.error().message.c_str()), 1;
        const double precompute = msSince(t0);
        RigFile file;
        file.features = rig->runtime.features;
        t0 = Clock::now();
        if (auto written = writeBakedRig(path, file, rig->runtime, methodName(method)); !written)
            return std::fprintf(stderr, "%s\n", written.error().message.c_str()), 1;
        const double bake = msSince(t0);
        std::vector<double> load, read, parse;
        std::optional<BakedRig> loaded;
        for (int k = 0; k < loads; ++k) {
            t0 = Clock::now();
            auto bytes = readWholeFile(path, "a baked rig");
            const double r = msSince(t0);
            auto baked = parseBakedRig(*bytes, path);
            if (!baked) return std::fprintf(stderr, "%s\n", baked.error().message.c_str()), 1;
            load.push_back(msSince(t0)), read.push_back(r), parse.push_back(load.back() - r);
            loaded.emplace(std::move(*baked));
        }
        // The loaded rig evaluates a frame exactly as the precomputed one.
        const Eigen::MatrixX3d target = rig->runtime.featureRest + 0.01 * Eigen::MatrixX3d::Random(features, 3);
        std::vector<float> a(3 * static_cast<size_t>(face.mesh.vertexCount())), b(a.size());
        evaluateOnCpu(rig->runtime.tables, *prepareFrame(rig->runtime, target, method, 0.5), a.data());
        evaluateOnCpu(loaded->runtime.tables, *prepareFrame(loaded->runtime, target, method, 0.5), b.data());
        const bool same = std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
        std::printf("%-10s %14.1f %9.1f %10.1f %9.2f %10.2f%% %10.2f %10.2f%s\n", methodName(method), precompute, bake, std::filesystem::file_size(path) / 1e6,
                    median(load), 100 * median(load) / precompute, median(read), median(parse), same ? "" : "  (FRAMES DIFFER)");
        if (!same) return 1;
    }
    std::filesystem::remove(path);
    return 0;
}
