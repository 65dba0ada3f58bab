#include "support/vulkan_environment.h"

#include <cstdlib>
#include <cstring>
#include <iostream>

namespace fd::test {
namespace {

std::unique_ptr<standalone::StandaloneDevice>& device() {
    static std::unique_ptr<standalone::StandaloneDevice> d;
    return d;
}

std::unique_ptr<vk::DeviceEvaluator>& evaluator() {
    static std::unique_ptr<vk::DeviceEvaluator> e;
    return e;
}

bool inCi() {
    const char* ci = std::getenv("CI");
    return ci && (std::strcmp(ci, "true") == 0 || std::strcmp(ci, "1") == 0);
}

class VulkanEnvironment : public ::testing::Environment {
public:
    void SetUp() override {
        standalone::StandaloneDeviceOptions options;
        options.validation = true;
        auto created = standalone::StandaloneDevice::create(options);
        if (!created) {
            // Locally a missing driver is a skip; in CI it must never look green.
            if (inCi()) FAIL() << "CI=true but no Vulkan device with validation: " << created.error().message;
            std::cerr << "[ vulkan ] no device, GPU tests skip: " << created.error().message << '\n';
            return;
        }
        device() = std::move(*created);
        auto made = vk::DeviceEvaluator::create(device()->context());
        if (!made) FAIL() << "DeviceEvaluator on " << device()->deviceName() << ": " << made.error().message;
        evaluator() = std::move(*made);
        std::cerr << "[ vulkan ] device: " << device()->deviceName() << ", validation layer on"
                  << (evaluator()->supportsBatches() ? ", batches" : ", no batches (no buffer device addresses)") << '\n';
    }
    void TearDown() override {
        if (!device()) return;
        evaluator().reset();
        // Includes what destroying the device reports: objects a test left alive.
        for (const auto& m : device()->shutdown()) ADD_FAILURE() << "validation: " << m;
        device().reset();
    }
};

const auto* const registered = ::testing::AddGlobalTestEnvironment(new VulkanEnvironment);

}  // namespace

standalone::StandaloneDevice* vulkanDevice() { return device().get(); }

vk::DeviceEvaluator& vulkanEvaluator() { return *evaluator(); }

void expectNoValidationMessages() {
    if (!device()) return;
    for (const auto& m : device()->validationMessages()) ADD_FAILURE() << "validation: " << m;
    device()->clearValidationMessages();
}

}  // namespace fd::test
