#include <facedrive/io/obj_sequence.h>

#include <cstdio>
#include <filesystem>
#include <unistd.h>

#include <facedrive/mesh/obj_reader.h>

namespace fd {

namespace fs = std::filesystem;

ObjSequenceWriter::ObjSequenceWriter(std::string folder, std::string temp, const Eigen::MatrixX3i& triangles)
    : m_folder(std::move(folder)), m_temp(std::move(temp)), m_triangles(triangles) {}

ObjSequenceWriter::ObjSequenceWriter(ObjSequenceWriter&& o) noexcept
    : m_folder(std::move(o.m_folder)), m_temp(std::move(o.m_temp)), m_triangles(std::move(o.m_triangles)), m_frame(o.m_frame), m_done(o.m_done) {
    o.m_done = true;
}

Result<ObjSequenceWriter> ObjSequenceWriter::open(const std::string& folder, const Eigen::MatrixX3i& triangles) {
    std::error_code ec;
    if (fs::exists(folder, ec) && !(fs::is_directory(folder, ec) && fs::is_empty(folder, ec)))
        return makeError(ErrorCode::IoError, folder + ": exists and is not an empty folder (an OBJ sequence needs a new or empty one)");
    std::string trimmed = folder;
    while (trimmed.size() > 1 && trimmed.back() == '/') trimmed.pop_back();
    ObjSequenceWriter w(trimmed, trimmed + ".tmp-" + std::to_string(::getpid()), triangles);
    if (!fs::create_directories(w.m_temp, ec) || ec) {
        w.m_done = true;
        return makeError(ErrorCode::IoError, folder + ": cannot create a folder beside it for writing");
    }
    return w;
}

Result<void> ObjSequenceWriter::write(const float* positions, int vertexCount) {
    Eigen::MatrixX3d v(vertexCount, 3);
    for (int i = 0; i < vertexCount; ++i) v.row(i) << positions[3 * i], positions[3 * i + 1], positions[3 * i + 2];
    char name[32];
    std::snprintf(name, sizeof name, "/frame_%04d.obj", m_frame++);
    return writeFileAtomically(m_temp + name, formatObj(v, m_triangles));
}

Result<void> ObjSequenceWriter::finish() {
    std::error_code ec;
    fs::remove(m_folder, ec);  // an empty folder given by the user is replaced
    fs::rename(m_temp, m_folder, ec);
    if (ec) return makeError(ErrorCode::IoError, m_folder + ": cannot move the finished sequence into place: " + ec.message());
    m_done = true;
    return {};
}

ObjSequenceWriter::~ObjSequenceWriter() {
    if (m_done) return;
    std::error_code ec;
    fs::remove_all(m_temp, ec);
}

}  // namespace fd
