// Writes a seed corpus for every harness with facedrive's own writers (and the C3D
// writer of the reader's tests), so fuzzing starts from files that parse.
//   make_seeds OUTDIR   ->  OUTDIR/<harness>/seed_N
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include <cmath>
#include <facedrive/capture/landmark_track.h>
#include <facedrive/capture/mocap_csv.h>
#include <facedrive/capture/mocap_trc.h>
#include <facedrive/io/gltf_export.h>
#include <facedrive/io/point_cache.h>
#include <facedrive/mesh/obj_reader.h>
#include <facedrive/precompute/rig.h>
#include <facedrive/toolkit/procedural_mesh.h>

#include <facedrive/io/rig_file.h>
#include <facedrive/live/osc_frames.h>
#include <facedrive/runtime/baked_rig.h>
#include "support/c3d_writer.h"

namespace fs = std::filesystem;
using namespace fd;

namespace {

void save(const fs::path& dir, int index, const std::string& bytes) {
    fs::create_directories(dir);
    std::ofstream(dir / ("seed_" + std::to_string(index)), std::ios::binary) << bytes;
}

/// A few frames of three markers, one with a gap.
MarkerSet smallCapture() {
    MarkerSet m;
    m.labels = {"Brow_L", "Jaw", "Lip_U"};
    m.rateHz = 60;
    m.units = "mm";
    m.positions = Eigen::MatrixXd::Random(4, 9) * 100.0;
    m.positions.block(2, 3, 1, 3).setConstant(std::numeric_limits<double>::quiet_NaN());
    return m;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: make_seeds OUTDIR\n");
        return 2;
    }
    const fs::path out = argv[1];
    const MarkerSet capture = smallCapture();
    save(out / "csv", 0, formatMocapCsv(capture));
    save(out / "trc", 0, formatTrc(capture, "seed.trc"));
    {  // a tracker's landmarks: three frames, the second without a face
        LandmarkTrack track;
        track.labels = faceLandmarkNames();
        track.width = 640, track.height = 480, track.fovDegrees = 45;
        track.points = Eigen::MatrixXd::Random(3, 2 * kFaceLandmarkCount).array() * 100 + 300;
        track.points.row(1).setConstant(std::numeric_limits<double>::quiet_NaN());
        track.times = {0.0, 1 / 30.0, 2 / 30.0};
        save(out / "landmarks", 0, formatLandmarkCsv(track));
    }

    const Mesh grid = toolkit::makeSlitGrid(6, 6, 1.0, 1.0, 2);
    save(out / "obj", 0, formatObj(grid.vertices, grid.triangles));
    {  // facedrive's own glb: the grid animated over three frames (morph targets, their weights' animation)
        std::vector<std::vector<float>> frames(3, std::vector<float>(static_cast<size_t>(3 * grid.vertexCount())));
        for (size_t k = 0; k < frames.size(); ++k)
            for (int v = 0; v < grid.vertexCount(); ++v)
                for (int c = 0; c < 3; ++c) frames[k][3 * v + c] = static_cast<float>(grid.vertices(v, c) + (c == 2 ? 0.1 * k * grid.vertices(v, 0) : 0.0));
        GltfExportOptions options;
        options.rateHz = 30;
        if (auto glb = formatGlb(grid, frames, options, "seed"); glb) save(out / "gltf", 0, *glb);
    }
    save(out / "obj", 1, "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvn 0 0 1\nf 1/1/1 2/1/1 4/1/1 3/1/1\nf -1 -2 -3\n");

    RigFile rig;
    rig.units = "cm";
    rig.features = {{"Brow_L", 3}, {"Jaw", 17}, {"Lip_U", 20}};
    rig.stabilize = {"Brow_L"};
    rig.alpha = 0.5;
    save(out / "rig_json", 0, formatRigFile(rig, "face.obj"));

    // Baked rigs of the slit grid: every table, and the required ones alone.
    const std::vector<FeaturePoint> features = {{"A", 8}, {"B", 11}, {"C", 26}, {"D", 29}, {"E", 45}};
    RigOptions options;
    for (int bare = 0; bare < 2; ++bare) {
        options.buildGrbf = options.buildBiharmonic = bare == 0;
        auto built = Rig::build(grid, features, options);
        if (!built) return std::fprintf(stderr, "seed rig: %s\n", built.error().message.c_str()), 1;
        save(out / "baked_rig", bare, formatBakedRig(rig, built->runtime, "seed"));
    }

    {  // the live protocol: a frame as `facedrive stream` sends it, and one with a lost marker
        fd::live::LiveFrame frame{12, {{"Nose", 1.5f, -2.f, 30.f}, {"LipUpper", 0.f, 1.f, 2.f}}, 0};
        const auto bytes = fd::live::encodeFrame(frame);
        save(out / "osc_frame", 0, std::string(bytes.begin(), bytes.end()));
        frame.markers[1].y = std::nanf("");
        const auto lost = fd::live::encodeFrame(frame);
        save(out / "osc_frame", 1, std::string(lost.begin(), lost.end()));
    }
    const fs::path pc2 = out / "pc2" / "seed_0";
    fs::create_directories(pc2.parent_path());
    auto cache = PointCacheWriter::open(pc2.string(), 5, 3);
    if (!cache) return std::fprintf(stderr, "%s\n", cache.error().message.c_str()), 1;
    const float points[15] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14};
    for (int k = 0; k < 3; ++k) cache->write(points);
    if (auto done = cache->finish(); !done) return std::fprintf(stderr, "%s\n", done.error().message.c_str()), 1;

    int index = 0;
    for (int processor : {84, 85, 86})
        for (bool floats : {false, true}) {
            test::C3dSpec spec;
            spec.processor = processor;
            spec.floats = floats;
            spec.labels = {"A", "B"};
            spec.points = 2;
            spec.frames = {{1, 2, 3, 0, 4, 5, 6, -1}, {1.5f, 2.5f, 3.5f, 0, 4, 5, 6, 0}};
            save(out / "c3d", index++, test::C3dWriter(spec).bytes());
        }
    return 0;
}
