// `facedrive info`: what is in an input file.
#include <filesystem>
#include <iostream>
#include <memory>

#include <facedrive/capture/mocap_reader.h>
#include <facedrive/core/quoted_text.h>
#include <facedrive/io/point_cache_recording.h>
#include <facedrive/mesh/mesh_check.h>
#include <facedrive/mesh/mesh_topology.h>
#include <facedrive/mesh/obj_reader.h>
#include <facedrive/standalone/standalone_device.h>
#include "commands.h"
#include "json_text.h"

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

int describeCapture(const std::string& path, bool json) {
    auto m = readMocap(path);
    if (!m) return reportError(m.error());
    if (json) {
        std::cout << "{\"file\":" << jsonString(path) << ",\"kind\":\"mocap\",\"markers\":" << m->markerCount() << ",\"frames\":" << m->frameCount()
                  << ",\"first_frame\":" << m->firstFrame << ",\"rate_hz\":" << m->rateHz << ",\"units\":" << jsonString(m->units)
                  << ",\"missing_samples\":" << m->missingCount() << ",\"labels\":[";
        for (int i = 0; i < m->markerCount(); ++i) std::cout << (i ? "," : "") << jsonString(m->labels[i]);
        std::cout << "],\"warnings\":[";
        for (size_t i = 0; i < m->warnings.size(); ++i) std::cout << (i ? "," : "") << jsonString(m->warnings[i]);
        std::cout << "]}\n";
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

int runInfo(const std::string& path, bool vulkan, bool json) {
    if (vulkan) return listVulkanDevices();
    if (path.empty()) return reportError(makeError(ErrorCode::InvalidInput, "info: give a FILE or --vulkan"));
    const std::string ext = std::filesystem::path(path).extension().string();
    if (ext == ".pc2" || ext == ".PC2") return describePointCache(path, json);
    if (ext != ".obj" && ext != ".OBJ") return describeCapture(path, json);
    auto mesh = loadMesh(path);
    if (!mesh) return reportError(mesh.error());
    const MeshReport r = describeMesh(*mesh);
    if (json) {
        std::cout << "{\"file\":" << jsonString(path) << ",\"kind\":\"mesh\",\"vertices\":" << r.vertices << ",\"triangles\":" << r.triangles
                  << ",\"surface_points\":" << r.surfacePoints << ",\"seam_points\":" << r.seamPoints << ",\"components\":" << r.components
                  << ",\"components_before_welding\":" << r.componentsAsFile << ",\"boundary_loops\":" << r.boundaryLoops.size() << "}\n";
        return 0;
    }
    std::cout << path << ": triangle mesh\n" << formatMeshReport(r);
    return 0;
}

}  // namespace

Command addInfoCommand(CLI::App& parent) {
    auto path = std::make_shared<std::string>();
    auto vulkan = std::make_shared<bool>(false), json = std::make_shared<bool>(false);
    CLI::App* app = parent.add_subcommand("info", "Describe an input file (mesh or capture), or list Vulkan devices");
    app->add_option("file", *path, "Mesh (.obj) or capture (.c3d, .trc, .csv)");
    app->add_flag("--vulkan", *vulkan, "List the Vulkan devices (for FACEDRIVE_VULKAN_DEVICE)");
    app->add_flag("--json", *json, "One JSON object");
    return {app, [path, vulkan, json] { return runInfo(*path, *vulkan, *json); }};
}

}  // namespace fd::cli
