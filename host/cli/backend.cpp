#include "backend.h"

namespace fd::cli {

void addBackendOption(CLI::App* app, std::string& backend) {
    app->add_option("--backend", backend, "Evaluator: cpu, or vulkan (device from FACEDRIVE_VULKAN_DEVICE, else the first GPU, else lavapipe)")
        ->check(CLI::IsMember({"cpu", "vulkan"}))
        ->capture_default_str();
}

}  // namespace fd::cli
