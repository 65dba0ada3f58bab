// `facedrive info`: what is in an input file.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include <facedrive/capture/capture_plan.h>
#include <facedrive/capture/mocap_reader.h>
#include <facedrive/core/quoted_text.h>
#include <facedrive/core/units.h>
#include <facedrive/io/gltf_mesh.h>
#include <facedrive/io/point_cache_recording.h>
#include <facedrive/io/rig_making.h>
#include <facedrive/mesh/mesh_check.h>
#include <facedrive/mesh/mesh_topology.h>
#include <facedrive/mesh/obj_reader.h>
#include <facedrive/standalone/standalone_device.h>
#include <facedrive/video/face_landmark_detector.h>
#include <facedrive/video/video_source.h>
#include "cleaning_options.h"
#include "commands.h"
#include "json_text.h"
#include "video_input.h"

namespace fd::cli {
namespace {

int listVulkanDevices() {
    auto devices = standalone::StandaloneDevice::listDevices();
    if (!devices) return reportError(devices.error());
    for (size_t i = 0; i < devices->size(); ++i) {
        const auto& d = (*devices)[i];
        std::cout << i << ": " << d.name << " (" << d.type << ", Vulkan " << VK_API_VERSION_MAJOR(d.apiVersion) << '.' << VK_API_VERSION_MINOR(d.apiVersion)
                  << '.' << VK_API_VERSION_PATCH(d.apiVersion) << ")\n";
    }
    if (devices->empty()) std::cout << "no Vulkan devices\n";
    return 0;
}

struct InfoArgs {
    std::string path;
    bool vulkan = false, json = false;
    std::string mocapUnits;
    CleaningArgs clean;
};

int describeCapture(const InfoArgs& args) {
    const std::string& path = args.path;
    auto m = readMocap(path);
    if (!m) return reportError(m.error());
    // What cleaning would find, in the units the capture is read in (none known: not looked for).
    const CaptureUnits units = decideCaptureUnits(args.mocapUnits, *m, 0, "");
    std::optional<CleaningReport> cleaning;
    if (!units.units.empty()) {
        CleaningOptions options = cleaningOptions(args.clean);
        options.mode = CleaningMode::Report;
        cleaning = cleanMarkers(*m, options, *metresPerUnit(units.units) * 1000.0);
    }
    if (args.json) {
        std::cout << "{\"file\":" << jsonString(path) << ",\"kind\":\"mocap\",\"markers\":" << m->markerCount() << ",\"frames\":" << m->frameCount()
                  << ",\"first_frame\":" << m->firstFrame << ",\"rate_hz\":" << m->rateHz << ",\"units\":" << jsonString(m->units)
                  << ",\"missing_samples\":" << m->missingCount() << ",\"labels\":[";
        for (int i = 0; i < m->markerCount(); ++i) std::cout << (i ? "," : "") << jsonString(m->labels[i]);
        std::cout << "],\"warnings\":[";
        for (size_t i = 0; i < m->warnings.size(); ++i) std::cout << (i ? "," : "") << jsonString(m->warnings[i]);
        std::cout << "],\"read_in\":" << jsonString(units.units) << "," << (cleaning ? cleaningJson(*cleaning) : "\"cleaning\":null") << "}\n";
        return 0;
    }
    std::cout << path << ": motion capture\n"
              << "markers:          " << m->markerCount() << '\n'
              << "frames:           " << m->frameCount() << " (first " << m->firstFrame << ")\n"
              << "rate:             " << (m->rateHz > 0 ? std::to_string(m->rateHz) + " Hz" : std::string("unknown")) << '\n'
              << "units:            " << (m->units.empty() ? "not given" : m->units) << '\n'
              << "missing samples:  " << m->missingCount() << " of " << static_cast<long>(m->frameCount()) * m->markerCount() << '\n'
              << "labels:          ";
    for (const auto& l : m->labels) std::cout << ' ' << printable(l);
    std::cout << '\n';
    for (const auto& w : m->warnings) std::cout << "warning:          " << printable(w) << '\n';
    if (!cleaning) {
        std::cout << "cleaning:         not looked for: the capture's units are unknown (give --mocap-units)\n";
        return 0;
    }
    std::cout << "cleaning:         " << cleaning->summary() << " (read in " << units.units << ", " << units.how << ")\n";
    for (const MarkerSwap& s : cleaning->swaps)
        std::cout << "  swapped:        " << printable(m->labels[s.a]) << " and " << printable(m->labels[s.b]) << ", frames " << s.frames.first << "-"
                  << s.frames.last << '\n';
    for (const MarkerCleaning& c : cleaning->markers) {
        if (c.rejected.empty() && c.frozen.empty()) continue;
        std::cout << "  " << printable(c.label) << ":";
        for (const FrameSpan& s : c.rejected) std::cout << " " << s.first << (s.last > s.first ? "-" + std::to_string(s.last) : "");
        for (const FrameSpan& s : c.frozen) std::cout << " frozen " << s.first << "-" << s.last;
        std::cout << '\n';
    }
    for (const UnresolvedJump& j : cleaning->jumps)
        std::cout << "  jump:           " << printable(m->labels[j.marker]) << " " << j.mm << " mm at frame " << j.frame << ", no return\n";
    return 0;
}

/// A PC2: its size, and whether it is a finished take or a live recording cut short.
int describePointCache(const std::string& path, bool json) {
    auto s = inspectPointCache(path);
    if (!s) return reportError(s.error());
    const char* state = s->interrupted ? "interrupted" : s->wholeSamples > s->headerSamples || s->partialBytes ? "longer than its header" : "complete";
    if (json) {
        std::cout << "{\"file\":" << jsonString(path) << ",\"kind\":\"pc2\",\"points\":" << s->points << ",\"frames\":" << s->headerSamples
                  << ",\"whole_samples\":" << s->wholeSamples << ",\"partial_bytes\":" << s->partialBytes << ",\"state\":\"" << state << "\"}\n";
        return 0;
    }
    std::cout << path << ": PC2 point cache\n"
              << "points:           " << s->points << '\n'
              << "frames:           " << s->headerSamples << " (what every reader reads)\n";
    if (s->interrupted)
        std::cout << "state:            an interrupted live recording (its .recording marker is beside it): " << s->headerSamples
                  << " frames up to its last flush are readable; " << s->wholeSamples - s->headerSamples << " more whole samples"
                  << (s->partialBytes ? " and a sample cut short" : "") << " after them\n";
    else std::cout << "state:            " << state << '\n';
    return 0;
}

/// A video: what FFmpeg says of it, and whether its first frame shows a face.
int describeVideo(const std::string& path, bool json) {
    auto source = video::VideoSource::open(path);
    if (!source) return reportError(source.error());
    video::VideoFrame frame;
    auto first = (*source)->next(frame);
    if (!first) return reportError(first.error());
    if (!*first) return reportError(makeError(ErrorCode::InvalidInput, quote(path) + ": no frame could be decoded"));
    auto detector = video::FaceLandmarkDetector::create();
    if (!detector) return reportError(detector.error());
    video::GrayImage gray;
    video::grayOf(frame.rgb.data(), frame.width, frame.height, gray);
    const size_t faces = (*detector)->findFaces(gray).size();
    if (json) {
        std::cout << "{\"file\":" << jsonString(path) << ",\"kind\":\"video\",\"width\":" << (*source)->width() << ",\"height\":" << (*source)->height()
                  << ",\"rate_hz\":" << (*source)->rateHz() << ",\"frames_said\":" << (*source)->frameCountHint() << ",\"faces_in_first_frame\":" << faces
                  << ",\"description\":" << jsonString((*source)->description()) << "}\n";
        return 0;
    }
    std::cout << printable(path) << ": video\n"
              << "stream:           " << (*source)->description() << '\n'
              << "frames:           " << (*source)->frameCountHint() << " (as the file says)\n"
              << "first frame:      " << faces << " face(s) found" << (faces == 0 ? " (the neutral frame is the first with a face)" : "") << '\n';
    return 0;
}

/// A landmark file (facedrive track's): its frames, image and how many show no face.
int describeLandmarks(const std::string& path, bool json) {
    auto t = readLandmarkCsv(path);
    if (!t) return reportError(t.error());
    if (json) {
        std::cout << "{\"file\":" << jsonString(path) << ",\"kind\":\"landmarks\",\"points\":" << t->pointCount() << ",\"frames\":" << t->frameCount()
                  << ",\"width\":" << t->width << ",\"height\":" << t->height << ",\"rate_hz\":" << t->rateHz << ",\"fov_degrees\":" << t->fovDegrees
                  << ",\"frames_without_face\":" << t->framesWithoutFace() << "}\n";
        return 0;
    }
    std::cout << printable(path) << ": facial landmarks\n"
              << "points:           " << t->pointCount() << (t->labels == faceLandmarkNames() ? " (iBUG 300-W's 68)" : "") << '\n'
              << "frames:           " << t->frameCount() << ", " << t->framesWithoutFace() << " without a face\n"
              << "rate:             " << t->rateHz << " Hz\n"
              << "image:            " << t->width << "x" << t->height << " pixels"
              << (t->fovDegrees > 0 ? ", " + std::to_string(t->fovDegrees) + " degrees vertically" : std::string(", field of view not given")) << '\n';
    return 0;
}

/// A mesh (OBJ or glTF): its checks, seams and topology, the units its size says, a glTF's
/// morph targets by name.
int describeMesh(const std::string& path, bool json) {
    std::vector<std::string> targets;
    Result<Mesh> mesh = Mesh();
    if (isGltfPath(path)) {
        auto gltf = readGltfMesh(path);
        if (!gltf) return reportError(gltf.error());
        mesh = std::move(gltf->mesh);
        targets = std::move(gltf->targetNames);
    } else {
        mesh = loadMesh(path);
    }
    if (!mesh) return reportError(mesh.error());
    const MeshReport r = fd::describeMesh(*mesh);
    const MeshUnits units = decideMeshUnits("", *mesh, path);
    if (json) {
        std::cout << "{\"file\":" << jsonString(path) << ",\"kind\":\"mesh\",\"vertices\":" << r.vertices << ",\"triangles\":" << r.triangles
                  << ",\"surface_points\":" << r.surfacePoints << ",\"seam_points\":" << r.seamPoints << ",\"components\":" << r.components
                  << ",\"components_before_welding\":" << r.componentsAsFile << ",\"boundary_loops\":" << r.boundaryLoops.size()
                  << ",\"units\":" << jsonString(units.units) << ",\"units_how\":" << jsonString(units.how) << ",\"morph_targets\":[";
        for (size_t i = 0; i < targets.size(); ++i) std::cout << (i ? "," : "") << jsonString(targets[i]);
        std::cout << "]}\n";
        return 0;
    }
    std::cout << printable(path) << ": triangle mesh\n" << formatMeshReport(r);
    std::cout << "units:            " << units.units << " (" << units.how << (units.unsure ? "; rig --units says" : "") << ")\n";
    std::cout << "morph targets:    " << targets.size();
    for (const auto& t : targets) std::cout << ' ' << printable(t);
    std::cout << '\n';
    return 0;
}

int runInfo(const InfoArgs& args) {
    const std::string& path = args.path;
    const bool json = args.json;
    if (args.vulkan) return listVulkanDevices();
    if (path.empty()) return reportError(makeError(ErrorCode::InvalidInput, "info: give a FILE or --vulkan"));
    const std::string ext = std::filesystem::path(path).extension().string();
    if (ext == ".pc2" || ext == ".PC2") return describePointCache(path, json);
    if (video::isVideoPath(path)) return describeVideo(path, json);
    if (video::isVideoCapture(path)) return describeLandmarks(path, json);
    const bool obj = ext == ".obj" || ext == ".OBJ";
    if (!obj && !isGltfPath(path)) return describeCapture(args);
    return describeMesh(path, json);
}

}  // namespace

Command addInfoCommand(CLI::App& parent) {
    auto a = std::make_shared<InfoArgs>();
    CLI::App* app =
        parent.add_subcommand("info", "Describe an input file (mesh, capture and what cleaning finds in it, video, landmarks, PC2), or list Vulkan devices");
    app->add_option("file", a->path, "Mesh (.obj, .glb, .gltf), capture (.c3d, .trc, .csv), video, landmark file (facedrive track) or point cache (.pc2)");
    app->add_flag("--vulkan", a->vulkan, "List the Vulkan devices (for FACEDRIVE_VULKAN_DEVICE)");
    app->add_flag("--json", a->json, "One JSON object");
    app->add_option("--mocap-units", a->mocapUnits, "Units of the capture (default: the file's, else what its markers' spread says)")
        ->check(CLI::IsMember({"mm", "cm", "m"}));
    addCleaningOptions(app, a->clean, false);
    return {app, [a] { return runInfo(*a); }};
}

}  // namespace fd::cli
