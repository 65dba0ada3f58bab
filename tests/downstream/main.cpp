// Runs the README's embed snippet the way a renderer would, on any Vulkan device, and
// checks the vertices it wrote against the CPU evaluator. Exit 0 on success.
#include <volk.h>

#include <cmath>
#include <cstdio>

#include "engine/cpu_evaluator.h"
#include "engine/demo_face.h"
#include "host/vulkan/standalone_device.h"
#include "readme_embed_snippet.h"

int main() {
    // The "renderer" owns the device (here facedrive's standalone one) and its buffers.
    auto device = fd::vk::StandaloneDevice::create();
    if (!device) {
        std::fprintf(stderr, "no Vulkan device: %s\n", device.error().message.c_str());
        return 1;
    }
    const fd::vk::DeviceContext ctx = (*device)->context();
    const fd::vk::Functions vk = *fd::vk::loadFunctions(ctx.instance, ctx.device, ctx.getInstanceProcAddr);
    const fd::DemoFace face = fd::makeDemoFace(40);
    auto rig = fd::Rig::build(face.mesh, face.features);
    if (!rig) return 1;
    const int nv = rig->mesh.vertexCount();
    fd::vk::GpuBuffer vertices = *fd::vk::createBuffer(vk, ctx, 32ull * nv, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                                                       VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    VkCommandBuffer cmd = *(*device)->allocateCommandBuffer();
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};

    fd::vk::OutputId output = 0;
    vkBeginCommandBuffer(cmd, &begin);
    std::unique_ptr<fd::vk::GpuRig> gpu = setUpFace(ctx, *rig, vertices.buffer, cmd, output);
    vkEndCommandBuffer(cmd);
    if (!gpu || !(*device)->submitAndWait(cmd)) return 1;
    gpu->releaseUploadBuffers();

    const Eigen::MatrixX3d target = rig->featureRest + fd::demoFeatureMotion(face, 0.3);
    vkResetCommandBuffer(cmd, 0);
    vkBeginCommandBuffer(cmd, &begin);
    animateFace(*gpu, *rig, target, 0, cmd, output);
    VkMemoryBarrier toHost{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    toHost.srcAccessMask = VK_ACCESS_VERTEX_ATTRIBUTE_READ_BIT;
    toHost.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_VERTEX_INPUT_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &toHost, 0, nullptr, 0, nullptr);
    vkEndCommandBuffer(cmd);
    if (!(*device)->submitAndWait(cmd)) return 1;

    auto frame = fd::prepareFrame(*rig, target, fd::kDefaultMethod, 0.5);
    std::vector<float> positions(3 * nv);
    fd::evaluateOnCpu(rig->tables, *frame, positions.data());
    const float* out = static_cast<const float*>(vertices.mapped);
    double worst = 0;
    for (int v = 0; v < nv; ++v)
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(double(out[8 * v + c]) - positions[3 * v + c]));
    gpu.reset();
    fd::vk::destroyBuffer(vk, ctx, vertices);
    std::printf("downstream embed on %s: %d vertices, max |gpu - cpu| = %g\n", (*device)->deviceName().c_str(), nv, worst);
    return worst < 1e-4 ? 0 : 1;
}
