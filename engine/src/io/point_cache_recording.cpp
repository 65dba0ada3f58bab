#include <facedrive/io/point_cache_recording.h>

#include <fcntl.h>
#include <unistd.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>

#include <facedrive/core/atomic_file.h>
#include <facedrive/io/point_cache.h>

namespace fd {
namespace {

constexpr off_t kSampleCountOffset = kPointCacheSampleCountOffset;
constexpr off_t kHeaderBytes = kPointCacheHeaderBytes;

Error systemError(const std::string& path, const char* what) { return makeError(ErrorCode::IoError, path + ": " + what + ": " + std::strerror(errno)); }

/// Writes all of `bytes` at `offset` (-1: at the end), through short writes and signals.
bool writeAll(int fd, const void* bytes, size_t size, off_t offset = -1) {
    const char* at = static_cast<const char*>(bytes);
    while (size > 0) {
        const ssize_t done = offset < 0 ? ::write(fd, at, size) : ::pwrite(fd, at, size, offset);
        if (done < 0 && errno == EINTR) continue;
        if (done <= 0) return false;
        at += done, size -= static_cast<size_t>(done);
        if (offset >= 0) offset += done;
    }
    return true;
}

}  // namespace

PointCacheRecording::PointCacheRecording(std::string path, int fd, int pointCount, double flushSeconds)
    : m_path(std::move(path)), m_fd(fd), m_pointCount(pointCount),
      m_flushEvery(std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(flushSeconds))),
      m_lastFlush(std::chrono::steady_clock::now()) {}

PointCacheRecording::PointCacheRecording(PointCacheRecording&& other) noexcept
    : m_path(std::move(other.m_path)), m_fd(other.m_fd), m_pointCount(other.m_pointCount), m_written(other.m_written), m_flushed(other.m_flushed),
      m_flushEvery(other.m_flushEvery), m_lastFlush(other.m_lastFlush), m_failed(other.m_failed) {
    other.m_fd = -1;
}

Result<PointCacheRecording> PointCacheRecording::open(const std::string& path, int pointCount, double flushSeconds) {
    if (pointCount <= 0) return makeError(ErrorCode::InvalidInput, path + ": a recording needs points");
    if (auto marked = writeFileAtomically(markerPath(path), "facedrive live is recording " + path + " (pid " + std::to_string(::getpid()) +
                                                                "); while this file exists the recording was not finished\n");
        !marked)
        return marked.error();
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) {
        std::filesystem::remove(markerPath(path));
        return systemError(path, "cannot open for recording");
    }
    const std::string header = formatPointCacheHeader(pointCount, 0);
    if (!writeAll(fd, header.data(), header.size()) || ::fdatasync(fd) != 0) {
        const Error error = systemError(path, "cannot write the header");
        ::close(fd);
        std::filesystem::remove(markerPath(path));
        return error;
    }
    return PointCacheRecording(path, fd, pointCount, flushSeconds);
}

Result<void> PointCacheRecording::flush() {
    // The data reaches the disk before the header counts it: a crash between the two
    // leaves a header that counts less than the file holds, never more.
    const std::int32_t count = m_written;
    if (::fdatasync(m_fd) != 0 || !writeAll(m_fd, &count, sizeof count, kSampleCountOffset) || ::fdatasync(m_fd) != 0) {
        m_failed = true;
        return systemError(m_path, "recording stopped, the take is kept up to its last flush");
    }
    m_flushed = m_written;
    m_lastFlush = std::chrono::steady_clock::now();
    return {};
}

Result<void> PointCacheRecording::write(const float* points) {
    if (m_failed || m_fd < 0) return makeError(ErrorCode::IoError, m_path + ": the recording has stopped");
    if (!writeAll(m_fd, points, static_cast<size_t>(m_pointCount) * 3 * sizeof(float))) {
        m_failed = true;
        return systemError(m_path, "recording stopped, the take is kept up to its last flush");
    }
    ++m_written;
    if (std::chrono::steady_clock::now() - m_lastFlush >= m_flushEvery) return flush();
    return {};
}

Result<void> PointCacheRecording::finish() {
    if (m_fd < 0) return {};
    Result<void> flushed = m_failed ? Result<void>{} : flush();
    if (m_failed && flushed) {  // a failed write: the header already counts what is whole; cut the rest
        ::ftruncate(m_fd, kHeaderBytes + static_cast<off_t>(m_flushed) * m_pointCount * 12);
    }
    ::close(m_fd);
    m_fd = -1;
    std::filesystem::remove(markerPath(m_path));
    return flushed;
}

PointCacheRecording::~PointCacheRecording() { (void)finish(); }

Result<PointCacheStatus> inspectPointCache(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return systemError(path, "cannot open for reading");
    std::string header(kHeaderBytes, '\0');
    struct stat info {};
    const ssize_t got = ::pread(fd, header.data(), header.size(), 0);
    const bool stated = ::fstat(fd, &info) == 0;
    ::close(fd);
    if (!stated) return systemError(path, "cannot read");
    auto parsed = parsePointCacheHeader(std::string_view(header).substr(0, std::max<ssize_t>(got, 0)), path);
    if (!parsed) return parsed.error();
    const int points = parsed->pointCount;
    PointCacheStatus status;
    status.points = points;
    status.headerSamples = parsed->sampleCount;
    const long long data = static_cast<long long>(info.st_size) - kHeaderBytes, sampleBytes = 12LL * points;
    status.wholeSamples = static_cast<int>(std::min<long long>(data / sampleBytes, INT32_MAX));
    status.partialBytes = static_cast<long>(data % sampleBytes);
    status.interrupted = std::filesystem::exists(PointCacheRecording::markerPath(path));
    return status;
}

}  // namespace fd
