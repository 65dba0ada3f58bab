#include "engine/point_cache.h"

#include <bit>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace fd {
namespace {

constexpr char kMagic[12] = {'P', 'O', 'I', 'N', 'T', 'C', 'A', 'C', 'H', 'E', '2', '\0'};

// PC2 is little-endian; so is every platform facedrive targets (asserted at build time).
static_assert(std::endian::native == std::endian::little, "PC2 I/O assumes a little-endian host");

template <class T>
void put(std::ostream& out, T value) { out.write(reinterpret_cast<const char*>(&value), sizeof(T)); }

}  // namespace

Result<PointCache> readPointCache(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return makeError(ErrorCode::IoError, path + ": cannot open for reading");
    char magic[12];
    std::int32_t version = 0, points = 0, samples = 0;
    float start = 0, rate = 0;
    in.read(magic, 12);
    in.read(reinterpret_cast<char*>(&version), 4);
    in.read(reinterpret_cast<char*>(&points), 4);
    in.read(reinterpret_cast<char*>(&start), 4);
    in.read(reinterpret_cast<char*>(&rate), 4);
    in.read(reinterpret_cast<char*>(&samples), 4);
    if (!in) return makeError(ErrorCode::InvalidInput, path + ": truncated PC2 header");
    if (std::memcmp(magic, kMagic, 12) != 0) return makeError(ErrorCode::InvalidInput, path + ": not a PC2 file (bad magic)");
    if (version != 1) return makeError(ErrorCode::InvalidInput, path + ": unsupported PC2 version " + std::to_string(version));
    if (points <= 0 || samples < 0) return makeError(ErrorCode::InvalidInput, path + ": invalid point or sample count in PC2 header");
    const auto expected = 32 + static_cast<std::uintmax_t>(points) * 12 * static_cast<std::uintmax_t>(samples);
    std::error_code ec;
    if (std::filesystem::file_size(path, ec) < expected)
        return makeError(ErrorCode::InvalidInput, path + ": PC2 data shorter than its header says (" + std::to_string(samples) + " samples of " +
                                                      std::to_string(points) + " points)");
    PointCache cache;
    cache.pointCount = points;
    cache.startFrame = start;
    cache.sampleRate = rate;
    cache.samples.assign(static_cast<size_t>(samples), std::vector<float>(static_cast<size_t>(points) * 3));
    for (auto& s : cache.samples) in.read(reinterpret_cast<char*>(s.data()), static_cast<std::streamsize>(s.size() * sizeof(float)));
    if (!in) return makeError(ErrorCode::IoError, path + ": read failed");
    return cache;
}

PointCacheWriter::PointCacheWriter(AtomicFileWriter file, int pointCount, int sampleCount)
    : m_file(std::move(file)), m_pointCount(pointCount), m_sampleCount(sampleCount) {}

Result<PointCacheWriter> PointCacheWriter::open(const std::string& path, int pointCount, int sampleCount) {
    auto file = AtomicFileWriter::open(path);
    if (!file) return file.error();
    std::ostream& out = file->stream();
    out.write(kMagic, 12);
    put<std::int32_t>(out, 1);
    put<std::int32_t>(out, pointCount);
    put<float>(out, 0.0f);  // start frame
    put<float>(out, 1.0f);  // one frame per sample (not Hz)
    put<std::int32_t>(out, sampleCount);
    return PointCacheWriter(std::move(*file), pointCount, sampleCount);
}

void PointCacheWriter::write(const float* points) {
    m_file.stream().write(reinterpret_cast<const char*>(points), static_cast<std::streamsize>(m_pointCount) * 3 * sizeof(float));
    ++m_written;
}

Result<void> PointCacheWriter::finish() {
    if (m_written != m_sampleCount)
        return makeError(ErrorCode::InvalidInput, "point cache: " + std::to_string(m_written) + " samples written, header announced " +
                                                      std::to_string(m_sampleCount));
    return m_file.commit();
}

}  // namespace fd
