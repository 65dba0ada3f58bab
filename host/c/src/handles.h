#pragma once
/// \file handles.h
/// What the C interface's opaque handles hold, and how every entry point reports: a
/// status for the caller, the message on the handle (or the thread's last error), and no
/// exception across the interface.
#include <memory>
#include <new>
#include <string>

#include <facedrive.h>
#include <facedrive/core/result.h>
#include <facedrive/io/rig_loading.h>
#include <facedrive/runtime/cpu_evaluator.h>
#include <facedrive/runtime/frame_solver.h>
#include <facedrive/vulkan/device_evaluator.h>
#include <facedrive/vulkan/gpu_rig.h>

struct fd_rig {
    std::shared_ptr<const fd::LoadedRig> rig;
    std::string error;
};

struct fd_solver {
    std::shared_ptr<const fd::LoadedRig> rig;  // kept alive: the solver reads it every frame
    fd::FrameSolver solver;
    fd::CpuEvaluator evaluator;
    fd::FrameParams frame;
    bool solved = false;
    std::string error;
};

struct fd_vk_device {
    std::shared_ptr<fd::vk::DeviceEvaluator> evaluator;
    std::string error;
};

struct fd_vk_face {
    std::shared_ptr<fd::vk::DeviceEvaluator> evaluator;  // declared first: destroyed after the face
    std::shared_ptr<const fd::LoadedRig> rig;
    std::unique_ptr<fd::vk::GpuRig> gpu;
    std::string error;
};

namespace fd::c {

/// The status of an error code.
fd_status statusOf(ErrorCode code);

/// Records `message` where the caller will look (a handle's slot, else this thread's
/// last error) and returns `status`.
fd_status fail(std::string* slot, fd_status status, std::string message);
inline fd_status fail(std::string* slot, const Error& error) { return fail(slot, statusOf(error.code), error.message); }

/// Runs `body` (returning fd_status); a C++ exception becomes FD_OUT_OF_MEMORY or
/// FD_INTERNAL_ERROR with its message in `slot`.
template <class Body>
fd_status guarded(std::string* slot, Body&& body) noexcept {
    try {
        return body();
    } catch (const std::bad_alloc&) {
        return fail(slot, FD_OUT_OF_MEMORY, "out of memory");
    } catch (const std::exception& e) {
        return fail(slot, FD_INTERNAL_ERROR, std::string("internal error: ") + e.what());
    } catch (...) {
        return fail(slot, FD_INTERNAL_ERROR, "internal error");
    }
}

/// FD_INVALID_ARGUMENT unless `count` is what the call reads or writes.
fd_status checkCount(std::string* slot, const char* call, size_t count, size_t expected);

}  // namespace fd::c
