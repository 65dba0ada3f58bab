#include <facedrive/core/atomic_file.h>

#include <unistd.h>
#include <cstdio>
#include <filesystem>

namespace fd {

AtomicFileWriter::AtomicFileWriter(std::string path, std::string tempPath)
    : m_path(std::move(path)), m_tempPath(std::move(tempPath)), m_stream(m_tempPath, std::ios::binary | std::ios::trunc) {}

AtomicFileWriter::AtomicFileWriter(AtomicFileWriter&& other) noexcept
    : m_path(std::move(other.m_path)), m_tempPath(std::move(other.m_tempPath)), m_stream(std::move(other.m_stream)), m_committed(other.m_committed) {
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

AtomicFolderWriter::AtomicFolderWriter(std::string folder, std::string tempFolder) : m_folder(std::move(folder)), m_tempFolder(std::move(tempFolder)) {}

AtomicFolderWriter::AtomicFolderWriter(AtomicFolderWriter&& other) noexcept
    : m_folder(std::move(other.m_folder)), m_tempFolder(std::move(other.m_tempFolder)), m_committed(other.m_committed) {
    other.m_committed = true;
}

Result<AtomicFolderWriter> AtomicFolderWriter::open(const std::string& folder, const std::string& what) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::exists(folder, ec) && !(fs::is_directory(folder, ec) && fs::is_empty(folder, ec)))
        return makeError(ErrorCode::IoError, folder + ": exists and is not an empty folder (" + what + " needs a new or empty one)");
    std::string trimmed = folder;  // "out/" must not put the temporary inside "out"
    while (trimmed.size() > 1 && trimmed.back() == '/') trimmed.pop_back();
    AtomicFolderWriter writer(trimmed, trimmed + ".tmp-" + std::to_string(::getpid()));
    fs::remove_all(writer.m_tempFolder, ec);  // left by a killed run of this process id
    if (!fs::create_directories(writer.m_tempFolder, ec) || ec) {
        writer.m_committed = true;
        return makeError(ErrorCode::IoError, folder + ": cannot create a folder beside it for writing");
    }
    return writer;
}

Result<void> AtomicFolderWriter::write(const std::string& relativePath, std::string_view bytes) {
    namespace fs = std::filesystem;
    const fs::path target = fs::path(m_tempFolder) / relativePath;
    std::error_code ec;
    fs::create_directories(target.parent_path(), ec);
    if (ec) return makeError(ErrorCode::IoError, m_folder + ": cannot create the folder for " + relativePath + " (" + ec.message() + ")");
    return writeFileAtomically(target.string(), bytes);
}

Result<void> AtomicFolderWriter::commit() {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::remove(m_folder, ec);  // an empty folder given by the user is replaced
    fs::rename(m_tempFolder, m_folder, ec);
    if (ec) return makeError(ErrorCode::IoError, m_folder + ": cannot move the finished folder into place: " + ec.message());
    m_committed = true;
    return {};
}

AtomicFolderWriter::~AtomicFolderWriter() {
    if (m_committed) return;
    std::error_code ec;
    std::filesystem::remove_all(m_tempFolder, ec);
}

}  // namespace fd
