#include <facedrive/core/atomic_file.h>

#include <cstdio>
#include <filesystem>
#include <unistd.h>

namespace fd {

AtomicFileWriter::AtomicFileWriter(std::string path, std::string tempPath)
    : m_path(std::move(path)), m_tempPath(std::move(tempPath)), m_stream(m_tempPath, std::ios::binary | std::ios::trunc) {}

AtomicFileWriter::AtomicFileWriter(AtomicFileWriter&& other) noexcept
    : m_path(std::move(other.m_path)), m_tempPath(std::move(other.m_tempPath)), m_stream(std::move(other.m_stream)),
      m_committed(other.m_committed) {
    other.m_committed = true;  // the moved-from object owns no temporary any more
}

Result<AtomicFileWriter> AtomicFileWriter::open(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) return makeError(ErrorCode::IoError, path + ": is a directory, cannot write a file there");
    AtomicFileWriter writer(path, path + ".tmp-" + std::to_string(::getpid()));
    if (!writer.m_stream) {
        writer.m_committed = true;  // nothing was created
        return makeError(ErrorCode::IoError, path + ": cannot open for writing");
    }
    return writer;
}

Result<void> AtomicFileWriter::commit() {
    m_stream.flush();
    const bool good = m_stream.good();
    m_stream.close();
    if (!good || m_stream.fail()) return makeError(ErrorCode::IoError, m_path + ": write failed (disk full?)");
    std::error_code ec;
    std::filesystem::rename(m_tempPath, m_path, ec);
    if (ec) return makeError(ErrorCode::IoError, m_path + ": cannot rename temporary into place: " + ec.message());
    m_committed = true;
    return {};
}

AtomicFileWriter::~AtomicFileWriter() {
    if (m_committed) return;
    m_stream.close();
    std::remove(m_tempPath.c_str());
}

Result<void> writeFileAtomically(const std::string& path, std::string_view bytes) {
    auto writer = AtomicFileWriter::open(path);
    if (!writer) return writer.error();
    writer->stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return writer->commit();
}

}  // namespace fd
