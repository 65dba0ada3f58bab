#pragma once
/// \file face_window.h
/// A real window showing one face as it moves: made the way a renderer embeds facedrive.
/// It owns a window (GLFW: X11 or Wayland), a device that presents to it, a swapchain,
/// its own command buffers, depth buffer and vertex buffer; the face's GpuRig (the
/// embeddable runtime) records the deformation into the window's command buffer and
/// writes positions and normals into the vertex buffer that the preview pipeline
/// (facedrive/preview/preview_pipeline.h) then draws. Two frames in flight. One window
/// per process at a time (it initialises and terminates GLFW).

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <facedrive/preview/preview_renderer.h>
#include <facedrive/runtime/frame_params.h>
#include <facedrive/runtime/rig_tables.h>

namespace fd::window {

using LatencyClock = std::chrono::steady_clock;

struct FaceWindowOptions {
    int width = 720, height = 720;
    std::string title = "facedrive";
    std::string deviceName;   ///< as StandaloneDeviceOptions::deviceName
    bool validation = false;  ///< the validation layer on (validationMessages())
    bool readBack = false;    ///< swapchain images can be read back (drawAndReadBack)
    /// Called as each drawn frame's timestamps come back, with the milliseconds from the
    /// `arrival` given to draw() to the device's writing of the last vertex. On a device
    /// with calibrated timestamps both ends are on the host's steady clock; otherwise it
    /// is host time to submission plus device time from the start of the frame's commands.
    std::function<void(double)> onVerticesWritten;
};

class FaceWindow {
public:
    /// Opens the window and makes everything a frame needs. `colours` (#V x 3 RGB in
    /// [0, 1]) fill the vertex buffer's colour once; `camera` and `background` frame every
    /// draw. Fails, naming the cause, without a display (set DISPLAY, or run under
    /// xvfb-run) or a device that can present to it.
    static Result<std::unique_ptr<FaceWindow>> create(const RigTables& rig, const Eigen::MatrixX3i& triangles, const std::vector<float>& colors,
                                                      const preview::PreviewCamera& camera, const Eigen::Vector3f& background,
                                                      const FaceWindowOptions& options);

    /// One frame of `pose`: waits for its frame slot, writes the parameters, records the
    /// deformation and the draw, submits and presents. Allocates nothing.
    Result<void> draw(const FrameParams& pose, LatencyClock::time_point arrival);

    /// Like draw(), and copies the swapchain image out before presenting it (waits for
    /// it): what was on screen, as RGBA. Needs FaceWindowOptions::readBack.
    Result<preview::RgbaImage> drawAndReadBack(const FrameParams& pose, LatencyClock::time_point arrival);

    /// Handles the window system's events; true once the user has closed the window.
    bool pollClosed();

    /// Waits for the frames in flight (their latencies are reported).
    Result<void> finish();

    const std::string& deviceName() const;
    bool calibratedLatency() const;
    std::vector<std::string> validationMessages() const;

    ~FaceWindow();
    FaceWindow(const FaceWindow&) = delete;
    FaceWindow& operator=(const FaceWindow&) = delete;

private:
    struct State;
    explicit FaceWindow(std::unique_ptr<State> state);
    Result<void> frame(const FrameParams& pose, LatencyClock::time_point arrival, bool readBack);
    std::unique_ptr<State> m;
};

}  // namespace fd::window
