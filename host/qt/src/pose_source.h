#pragma once
/// \file pose_source.h
/// Where the face's poses come from: a take from a file (TakePlayer) or markers arriving
/// live over OSC (LiveSource). The view asks for the pose of each frame it draws.
#include <string>
#include <vector>

#include <facedrive/core/result.h>
#include <facedrive/io/rig_loading.h>
#include <facedrive/runtime/frame_params.h>
#include <facedrive/runtime/rig_runtime.h>

namespace fd::qt {

class PoseSource {
public:
    virtual ~PoseSource() = default;
    const RigRuntime& rig() const { return m_rig.runtime; }
    /// The take's frames to scrub through; 0 for a live stream.
    virtual int frameCount() const = 0;
    virtual double rateHz() const = 0;
    virtual const std::string& method() const = 0;
    /// The methods this rig can run, by name.
    std::vector<std::string> methods() const;
    /// Switches the method; allocates, so the user's switch, not a frame, calls it.
    virtual Result<void> useMethod(const std::string& method) = 0;
    /// The pose to show at the take's frame `frame` (live: the newest frame received) into
    /// `params`, its buffers reused; false when it has not changed since the last call.
    /// Allocates nothing once running.
    virtual Result<bool> pose(int frame, FrameParams& params) = 0;

protected:
    /// Loads the rig with every method's tables but GRBF's (everyMethodButGrbf).
    Result<void> loadRig(const std::string& path);
    /// The method named `name`, if this rig can run it.
    Result<DeformationMethod> runnable(const std::string& name) const;
    LoadedRig m_rig;
};

}  // namespace fd::qt
