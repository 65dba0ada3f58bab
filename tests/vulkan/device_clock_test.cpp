// Device timestamps on the host's clock (what the live path's Vulkan latencies use): a
// timestamp the device writes during a submission falls between the host's readings taken
// just before the submission and just after it finished.
#include <facedrive/standalone/device_clock.h>

#include <gtest/gtest.h>
#include <volk.h>

#include <thread>

#include "support/vulkan_environment.h"

namespace fd {
namespace {

TEST(DeviceClock, ATimestampFallsBetweenTheHostTimesAroundIt) {
    FD_REQUIRE_VULKAN();
    standalone::StandaloneDevice& device = *test::vulkanDevice();
    auto clock = standalone::DeviceClock::of(device);
    if (!clock || !clock->calibrated()) GTEST_SKIP() << device.deviceName() << " has no calibrated timestamps";
    VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    info.queryCount = 2;
    VkQueryPool pool = VK_NULL_HANDLE;
    ASSERT_EQ(vkCreateQueryPool(device.device(), &info, nullptr, &pool), VK_SUCCESS);
    auto cmd = device.allocateCommandBuffer();
    ASSERT_TRUE(cmd.ok());
    for (int round = 0; round < 5; ++round) {
        VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
        begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
        vkBeginCommandBuffer(*cmd, &begin);
        vkCmdResetQueryPool(*cmd, pool, 0, 2);
        vkCmdWriteTimestamp(*cmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, pool, 0);
        vkCmdWriteTimestamp(*cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, pool, 1);
        vkEndCommandBuffer(*cmd);
        const auto before = std::chrono::steady_clock::now();
        ASSERT_TRUE(device.submitAndWait(*cmd).ok());
        const auto after = std::chrono::steady_clock::now();
        uint64_t ticks[2] = {0, 0};
        ASSERT_EQ(vkGetQueryPoolResults(device.device(), pool, 0, 2, sizeof ticks, ticks, sizeof(uint64_t), VK_QUERY_RESULT_64_BIT), VK_SUCCESS);
        const double onDevice = clock->millisecondsBetween(ticks[0], ticks[1]), onHost = std::chrono::duration<double, std::milli>(after - before).count();
        EXPECT_GE(onDevice, 0.0);
        EXPECT_LT(onDevice, onHost + 0.05);
        std::this_thread::sleep_for(std::chrono::milliseconds(3));  // "now" is later: toHost must count back
        auto written = clock->toHost(ticks[1]);
        ASSERT_TRUE(written.ok()) << written.error().message;
        const auto slack = std::chrono::microseconds(50);  // the calibration's own deviation
        EXPECT_GE(*written, before - slack) << "round " << round;
        EXPECT_LE(*written, after + slack) << "round " << round;
    }
    vkDestroyQueryPool(device.device(), pool, nullptr);
    test::expectNoValidationMessages();
}

}  // namespace
}  // namespace fd
