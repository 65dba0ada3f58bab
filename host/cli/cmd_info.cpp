// `facedrive info`: what is in an input file.
#include <iostream>
#include <memory>

#include "engine/mesh_check.h"
#include "engine/obj_reader.h"
#include "host/cli/commands.h"
#include "host/vulkan/standalone_device.h"

namespace fd::cli {
namespace {

int listVulkanDevices() {
    auto devices = vk::StandaloneDevice::listDevices();
    if (!devices) return reportError(devices.error());
    for (size_t i = 0; i < devices->size(); ++i) {
        const auto& d = (*devices)[i];
        std::cout << i << ": " << d.name << " (" << d.type << ", Vulkan " << VK_API_VERSION_MAJOR(d.apiVersion) << '.'
                  << VK_API_VERSION_MINOR(d.apiVersion) << '.' << VK_API_VERSION_PATCH(d.apiVersion) << ")\n";
    }
    if (devices->empty()) std::cout << "no Vulkan devices\n";
    return 0;
}

int runInfo(const std::string& path, bool vulkan) {
    if (vulkan) return listVulkanDevices();
    if (path.empty()) return reportError(makeError(ErrorCode::InvalidInput, "info: give a FILE or --vulkan"));
    auto mesh = loadMesh(path);
    if (!mesh) return reportError(mesh.error());
    std::cout << path << ": triangle mesh\n" << formatMeshReport(describeMesh(*mesh));
    return 0;
}

}  // namespace

Command addInfoCommand(CLI::App& parent) {
    auto path = std::make_shared<std::string>();
    auto vulkan = std::make_shared<bool>(false);
    CLI::App* app = parent.add_subcommand("info", "Describe an input file (mesh: counts, components, boundary loops), or list Vulkan devices");
    app->add_option("file", *path, "Input file (OBJ)");
    app->add_flag("--vulkan", *vulkan, "List the Vulkan devices (for FACEDRIVE_VULKAN_DEVICE)");
    return {app, [path, vulkan] { return runInfo(*path, *vulkan); }};
}

}  // namespace fd::cli
