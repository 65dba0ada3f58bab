#include <facedrive/io/mdd_cache.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

namespace fd {
namespace {

/// A 32-bit value in big-endian byte order.
template <class T>
void putBigEndian(std::ostream& out, T value) {
    static_assert(sizeof(T) == 4);
    std::uint32_t bits;
    std::memcpy(&bits, &value, 4);
    if constexpr (std::endian::native == std::endian::little) bits = __builtin_bswap32(bits);
    out.write(reinterpret_cast<const char*>(&bits), 4);
}

}  // namespace

MddWriter::MddWriter(AtomicFileWriter file, int pointCount, int frameCount) : m_file(std::move(file)), m_pointCount(pointCount), m_frameCount(frameCount) {}

Result<MddWriter> MddWriter::open(const std::string& path, int pointCount, int frameCount, double rateHz) {
    if (!(rateHz > 0.0) || !std::isfinite(rateHz))
        return makeError(ErrorCode::InvalidInput, path + ": frame rate " + std::to_string(rateHz) + " Hz; an MDD file needs a positive one");
    auto file = AtomicFileWriter::open(path);
    if (!file) return file.error();
    std::ostream& out = file->stream();
    putBigEndian<std::int32_t>(out, frameCount);
    putBigEndian<std::int32_t>(out, pointCount);
    for (int k = 0; k < frameCount; ++k) putBigEndian<float>(out, static_cast<float>(k / rateHz));
    return MddWriter(std::move(*file), pointCount, frameCount);
}

void MddWriter::write(const float* points) {
    std::ostream& out = m_file.stream();
    for (int i = 0; i < 3 * m_pointCount; ++i) putBigEndian<float>(out, points[i]);
    ++m_written;
}

Result<void> MddWriter::finish() {
    if (m_written != m_frameCount)
        return makeError(ErrorCode::InvalidInput,
                         "MDD cache: " + std::to_string(m_written) + " frames written, header announced " + std::to_string(m_frameCount));
    return m_file.commit();
}

}  // namespace fd
