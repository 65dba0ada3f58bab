#pragma once
/// \file point_cache.h
/// PC2 point caches (Blender's Mesh Cache modifier, 3ds Max): "POINTCACHE2\0", int32
/// version 1, int32 points, float start frame, float sample rate, int32 samples, then
/// samples x points x 3 little-endian floats. facedrive writes start frame 0 and sample
/// rate 1.0: the field counts frames per sample, it is not a rate in Hz.

#include <string>
#include <string_view>
#include <vector>

#include <facedrive/core/atomic_file.h>
#include <facedrive/core/result.h>

namespace fd {

/// A whole point cache in memory.
struct PointCache {
    int pointCount = 0;
    float startFrame = 0.0f;
    float sampleRate = 1.0f;
    std::vector<std::vector<float>> samples;  ///< each pointCount x 3
};

/// The 32 bytes before the samples, and where the sample count lies in them (a recording
/// rewrites it as it grows).
inline constexpr size_t kPointCacheHeaderBytes = 32;
inline constexpr size_t kPointCacheSampleCountOffset = 28;
struct PointCacheHeader {
    int pointCount = 0;
    float startFrame = 0.0f;
    float sampleRate = 1.0f;
    int sampleCount = 0;
};
/// The header's bytes: version 1, facedrive's start frame 0 and one frame per sample.
std::string formatPointCacheHeader(int pointCount, int sampleCount);
/// The header at the start of `bytes` (at least kPointCacheHeaderBytes), checked: magic,
/// version, counts. `name` prefixes errors.
Result<PointCacheHeader> parsePointCacheHeader(std::string_view bytes, const std::string& name);

/// Reads a PC2 file; errors name the file and what is wrong (magic, version, size).
Result<PointCache> readPointCache(const std::string& path);

/// Parses the bytes of a PC2 file; `name` prefixes the errors.
Result<PointCache> parsePointCache(const std::string& bytes, const std::string& name);

/// Streams samples into a PC2 file that appears only when finish() succeeds.
class PointCacheWriter {
public:
    /// Opens a temporary beside `path` for `sampleCount` samples of `pointCount` points;
    /// a negative `sampleCount`: as many as are written (a live recording).
    static Result<PointCacheWriter> open(const std::string& path, int pointCount, int sampleCount);

    /// Appends one sample (pointCount x 3 floats).
    void write(const float* points);

    /// Checks that every announced sample was written, then renames into place.
    Result<void> finish();

private:
    PointCacheWriter(AtomicFileWriter file, int pointCount, int sampleCount);
    AtomicFileWriter m_file;
    int m_pointCount = 0, m_sampleCount = 0, m_written = 0;
};

}  // namespace fd
