#pragma once
/// \file gpu_evaluator.h
/// The Vulkan evaluator as an fd::Evaluator with host read-back: what the command line
/// and the tests use. A renderer uses GpuRig directly and never reads back.

#include <chrono>
#include <memory>
#include <optional>

#include <facedrive/runtime/evaluator.h>
#include <facedrive/runtime/rig_tables.h>
#include <facedrive/standalone/device_buffer.h>
#include <facedrive/standalone/standalone_device.h>
#include <facedrive/standalone/timestamp_queries.h>
#include <facedrive/vulkan/gpu_rig.h>

namespace fd::standalone {

/// Evaluates frames of one rig on a StandaloneDevice and copies the result to the host.
class GpuEvaluator final : public Evaluator {
public:
    /// Creates its DeviceEvaluator and GpuRig, uploads the tables (waiting for the upload)
    /// and a host-visible output of 6 floats per vertex (position, normal). `shape`
    /// overrides the dispatch shape the device would get (0: its choice).
    static Result<std::unique_ptr<GpuEvaluator>> create(StandaloneDevice& device, const RigTables& rig, vk::DispatchShape shape = {0, 0});

    Result<void> evaluate(const FrameParams& frame, float* positions, float* normals) override;

    /// The normals shader alone on a pose made elsewhere (a cached frame): #V x 3
    /// positions in, #V x 3 unit normals out.
    Result<void> normalsOf(const float* positions, float* normals);
    std::string description() const override;

    /// From now on, times each evaluation's vertex writes (verticesWritten()): a timestamp
    /// after its dispatches, put on the host's steady clock. False, and nothing timed,
    /// where the device cannot calibrate its timestamps against the host's clock.
    Result<bool> timeVertexWrites();
    /// When the device wrote the last evaluation's vertices, where they are timed.
    std::optional<std::chrono::steady_clock::time_point> verticesWritten() const { return m_written; }

    /// The raw output of the last evaluation (#V x 6), before de-interleaving.
    const float* mappedOutput() const { return static_cast<const float*>(m_output.mapped()); }
    /// Fills the output with `value` (tests poison it to catch unwritten vertices).
    void fillOutput(float value);

    ~GpuEvaluator() override;

private:
    GpuEvaluator(StandaloneDevice& device) : m_device(device) {}
    /// The device's submit and wait, and a lost device told to the face's evaluator (its
    /// next calls then refuse at once).
    Result<void> submit();
    StandaloneDevice& m_device;
    std::unique_ptr<vk::DeviceEvaluator> m_evaluator;
    std::unique_ptr<vk::GpuRig> m_rig;
    DeviceBuffer m_output;
    DeviceBuffer m_positions;  ///< normalsOf's upload (#V vec4), made on first use
    vk::OutputId m_outputId = 0;
    VkCommandBuffer m_cmd = VK_NULL_HANDLE;
    std::optional<TimestampQueries> m_query;  // with timeVertexWrites(): one timestamp, the vertices written, on a calibrated clock
    std::optional<std::chrono::steady_clock::time_point> m_written;
};

}  // namespace fd::standalone
