#include <facedrive/io/point_cache.h>

#include <algorithm>

#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>

#include <facedrive/core/file_reading.h>

namespace fd {
namespace {

constexpr char kMagic[12] = {'P', 'O', 'I', 'N', 'T', 'C', 'A', 'C', 'H', 'E', '2', '\0'};

// PC2 is little-endian; so is every platform facedrive targets (asserted at build time).
static_assert(std::endian::native == std::endian::little, "PC2 I/O assumes a little-endian host");

template <class T>
void put(std::ostream& out, T value) {
    out.write(reinterpret_cast<const char*>(&value), sizeof(T));
}

}  // namespace

std::string formatPointCacheHeader(int pointCount, int sampleCount) {
    std::string header(kPointCacheHeaderBytes, '\0');
    const std::int32_t version = 1, points = pointCount, samples = sampleCount;
    const float start = 0.0f, rate = 1.0f;  // one frame per sample (not Hz)
    std::memcpy(header.data(), kMagic, 12);
    std::memcpy(header.data() + 12, &version, 4), std::memcpy(header.data() + 16, &points, 4), std::memcpy(header.data() + 20, &start, 4);
    std::memcpy(header.data() + 24, &rate, 4), std::memcpy(header.data() + kPointCacheSampleCountOffset, &samples, 4);
    return header;
}

Result<PointCacheHeader> parsePointCacheHeader(std::string_view bytes, const std::string& name) {
    if (bytes.size() < kPointCacheHeaderBytes)
        return makeError(ErrorCode::InvalidInput, name + ": truncated PC2 header (" + std::to_string(bytes.size()) + " bytes)");
    if (std::memcmp(bytes.data(), kMagic, 12) != 0) return makeError(ErrorCode::InvalidInput, name + ": not a PC2 file (bad magic)");
    const auto field = [&](size_t offset, auto value) {
        std::memcpy(&value, bytes.data() + offset, sizeof value);
        return value;
    };
    const std::int32_t version = field(12, std::int32_t{}), points = field(16, std::int32_t{}), samples = field(28, std::int32_t{});
    if (version != 1) return makeError(ErrorCode::InvalidInput, name + ": unsupported PC2 version " + std::to_string(version));
    if (points <= 0 || samples < 0)
        return makeError(ErrorCode::InvalidInput,
                         name + ": invalid PC2 header counts (" + std::to_string(points) + " points, " + std::to_string(samples) + " samples)");
    return PointCacheHeader{points, field(20, float{}), field(24, float{}), samples};
}

Result<PointCache> parsePointCache(const std::string& bytes, const std::string& name) {
    auto header = parsePointCacheHeader(bytes, name);
    if (!header) return header.error();
    const std::int32_t points = header->pointCount, samples = header->sampleCount;
    constexpr size_t kHeader = kPointCacheHeaderBytes;
    // Compared by division: points x samples x 12 can overflow 64 bits in a hostile header.
    const size_t sampleBytes = static_cast<size_t>(points) * 12;
    if (samples > 0 && (bytes.size() - kHeader) / sampleBytes < static_cast<size_t>(samples))
        return makeError(ErrorCode::InvalidInput, name + ": PC2 data shorter than its header says (" + std::to_string(samples) + " samples of " +
                                                      std::to_string(points) + " points, " + std::to_string(bytes.size()) + " bytes)");
    PointCache cache;
    cache.pointCount = points;
    cache.startFrame = header->startFrame;
    cache.sampleRate = header->sampleRate;
    cache.samples.resize(static_cast<size_t>(samples));
    for (size_t k = 0; k < cache.samples.size(); ++k) {
        cache.samples[k].resize(static_cast<size_t>(points) * 3);
        std::memcpy(cache.samples[k].data(), bytes.data() + kHeader + k * sampleBytes, sampleBytes);
    }
    return cache;
}

Result<PointCache> readPointCache(const std::string& path) {
    auto bytes = readWholeFile(path, "a PC2 file");
    if (!bytes) return bytes.error();
    return parsePointCache(*bytes, path);
}

PointCacheWriter::PointCacheWriter(AtomicFileWriter file, int pointCount, int sampleCount)
    : m_file(std::move(file)), m_pointCount(pointCount), m_sampleCount(sampleCount) {}

Result<PointCacheWriter> PointCacheWriter::open(const std::string& path, int pointCount, int sampleCount) {
    auto file = AtomicFileWriter::open(path);
    if (!file) return file.error();
    file->stream() << formatPointCacheHeader(pointCount, std::max(sampleCount, 0));  // unknown: patched by finish()
    return PointCacheWriter(std::move(*file), pointCount, sampleCount);
}

void PointCacheWriter::write(const float* points) {
    m_file.stream().write(reinterpret_cast<const char*>(points), static_cast<std::streamsize>(m_pointCount) * 3 * sizeof(float));
    ++m_written;
}

Result<void> PointCacheWriter::finish() {
    if (m_sampleCount < 0) {
        std::ostream& out = m_file.stream();
        out.seekp(static_cast<std::streamoff>(kPointCacheSampleCountOffset));
        put<std::int32_t>(out, m_written);
        out.seekp(0, std::ios::end);
        m_sampleCount = m_written;
    }
    if (m_written != m_sampleCount)
        return makeError(ErrorCode::InvalidInput,
                         "point cache: " + std::to_string(m_written) + " samples written, header announced " + std::to_string(m_sampleCount));
    return m_file.commit();
}

}  // namespace fd
