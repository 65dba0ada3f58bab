#pragma once
/// \file mdd_cache.h
/// MDD point caches (Blender's MDD importer, 3ds Max, LightWave): big-endian int32
/// frames, int32 points, float32 time in seconds of each frame, then frames x points x 3
/// float32. Unlike PC2 it carries the animation's real time base.

#include <string>

#include <facedrive/core/atomic_file.h>
#include <facedrive/core/result.h>

namespace fd {

/// Streams frames into an MDD file that appears only when finish() succeeds.
class MddWriter {
public:
    /// Opens a temporary beside `path` for `frameCount` frames of `pointCount` points
    /// played at `rateHz` (frame k at k / rateHz seconds).
    static Result<MddWriter> open(const std::string& path, int pointCount, int frameCount, double rateHz);

    /// Appends one frame (pointCount x 3 floats, native order).
    void write(const float* points);

    /// Checks that every announced frame was written, then renames into place.
    Result<void> finish();

private:
    MddWriter(AtomicFileWriter file, int pointCount, int frameCount);
    AtomicFileWriter m_file;
    int m_pointCount = 0, m_frameCount = 0, m_written = 0;
};

}  // namespace fd
