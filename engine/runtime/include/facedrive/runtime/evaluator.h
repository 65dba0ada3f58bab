#pragma once
/// \file evaluator.h
/// A per-frame evaluator backend (CPU reference, Vulkan compute) seen from the tools
/// that drive whole animations.

#include <string>

#include <facedrive/core/result.h>
#include <facedrive/runtime/frame_params.h>

namespace fd {

/// Evaluates frames of one rig into host memory.
class Evaluator {
public:
    virtual ~Evaluator() = default;
    /// Writes #V x 3 positions and, when not null, #V x 3 unit normals.
    virtual Result<void> evaluate(const FrameParams& frame, float* positions, float* normals) = 0;
    /// Backend and device, e.g. "cpu (2 threads)" or "vulkan: llvmpipe (LLVM 15.0.6, 256 bits)".
    virtual std::string description() const = 0;
};

}  // namespace fd
