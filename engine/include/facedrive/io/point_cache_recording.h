#pragma once
/// \file point_cache_recording.h
/// A live take recorded as a PC2 point cache that survives anything: written in place (a
/// take happens once; it cannot wait for an atomic rename), samples appended as they come,
/// the header's sample count rewritten and the data flushed to the disk at least every
/// `flushSeconds`, so that at any moment, even after a SIGKILL or a power cut, the file
/// is a valid PC2 holding every frame up to the last flush. A marker file
/// `<path>.recording` lies beside it while recording; finish() removes it, so a marker
/// that outlives its process says the take was interrupted (facedrive info reports it).
#include <chrono>
#include <string>

#include <facedrive/core/result.h>

namespace fd {

class PointCacheRecording {
public:
    /// Creates (or truncates) `path` for samples of `pointCount` points, and its marker.
    static Result<PointCacheRecording> open(const std::string& path, int pointCount, double flushSeconds = 0.5);
    PointCacheRecording(PointCacheRecording&& other) noexcept;
    PointCacheRecording& operator=(PointCacheRecording&&) = delete;
    PointCacheRecording(const PointCacheRecording&) = delete;
    ~PointCacheRecording();  ///< finishes a recording nobody finished (an error path), as finish() would

    /// Appends one sample (pointCount x 3 floats); flushes when flushSeconds have passed
    /// since the last flush. Allocates nothing. After an error (a full disk) the file keeps
    /// what was flushed and every later call fails the same way.
    Result<void> write(const float* points);
    /// The header made final, the data synced, the marker removed.
    Result<void> finish();

    int written() const { return m_written; }
    int flushed() const { return m_flushed; }  ///< samples the header counts
    static std::string markerPath(const std::string& path) { return path + ".recording"; }

private:
    PointCacheRecording(std::string path, int fd, int pointCount, double flushSeconds);
    Result<void> flush();

    std::string m_path;
    int m_fd = -1;
    int m_pointCount = 0, m_written = 0, m_flushed = 0;
    std::chrono::steady_clock::duration m_flushEvery;
    std::chrono::steady_clock::time_point m_lastFlush;
    bool m_failed = false;
};

/// What a PC2 file holds, read without loading its samples.
struct PointCacheStatus {
    int points = 0;
    int headerSamples = 0;     ///< what its header counts: what every reader reads
    int wholeSamples = 0;      ///< complete samples in the file (an interrupted recording has more than its header counts)
    long partialBytes = 0;     ///< bytes of a sample cut short
    bool interrupted = false;  ///< its recording marker outlived the recording
};
Result<PointCacheStatus> inspectPointCache(const std::string& path);

}  // namespace fd
