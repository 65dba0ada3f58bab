#pragma once
/// \file preview_renderer.h
/// Headless previews: the preview pipeline (preview_pipeline.h) drawing one mesh into an
/// offscreen image that is read back as RGBA8. Runs on a standalone::StandaloneDevice
/// (lavapipe here, any GPU elsewhere); the command line's `render` builds on it.

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <facedrive/core/result.h>
#include <facedrive/preview/device_image.h>
#include <facedrive/preview/preview_pipeline.h>
#include <facedrive/standalone/device_buffer.h>
#include <facedrive/standalone/standalone_device.h>

namespace fd::preview {

/// Row-major RGBA8 pixels, top row first.
struct RgbaImage {
    int width = 0, height = 0;
    std::vector<uint8_t> pixels;
};

/// Where the camera is and how it projects (Vulkan clip space: y down, depth 0..1).
struct PreviewCamera {
    Eigen::Matrix4f viewProjection = Eigen::Matrix4f::Identity();
    Eigen::Vector3f eye = Eigen::Vector3f::Zero();
    Eigen::Vector3f lightDirection = Eigen::Vector3f(0.3f, 0.5f, 1.0f);  ///< towards the key light
    float ambient = 0.25f;
};

/// A perspective camera at `eye` looking at `target`, +Y up, vertical field of view in
/// radians, width / height aspect.
PreviewCamera lookAt(const Eigen::Vector3f& eye, const Eigen::Vector3f& target, float fovY, float aspect, float near, float far);

class PreviewRenderer {
public:
    /// Buffers for `vertexCount` vertices and the triangles, a width x height colour and
    /// depth target, and the pipeline. Fails if the device's queue cannot draw.
    static Result<std::unique_ptr<PreviewRenderer>> create(standalone::StandaloneDevice& device, int width, int height, const Eigen::MatrixX3i& triangles,
                                                           int vertexCount);

    /// Draws #V x 3 positions, normals and RGB colours in [0, 1] on `background` and reads the image back.
    Result<RgbaImage> render(const float* positions, const float* normals, const float* colors, const PreviewCamera& camera,
                             const Eigen::Vector3f& background = Eigen::Vector3f(0.16f, 0.17f, 0.19f));

    ~PreviewRenderer();
    PreviewRenderer(const PreviewRenderer&) = delete;
    PreviewRenderer& operator=(const PreviewRenderer&) = delete;

private:
    explicit PreviewRenderer(standalone::StandaloneDevice& device) : m_device(device) {}
    Result<void> createTargets();

    standalone::StandaloneDevice& m_device;
    int m_width = 0, m_height = 0, m_vertexCount = 0;
    uint32_t m_indexCount = 0;
    standalone::DeviceBuffer m_vertices, m_indices, m_readback;
    DeviceImage m_color, m_depth;
    std::unique_ptr<PreviewPipeline> m_pipeline;
    VkFramebuffer m_framebuffer = VK_NULL_HANDLE;
    VkCommandBuffer m_cmd = VK_NULL_HANDLE;
};

}  // namespace fd::preview
