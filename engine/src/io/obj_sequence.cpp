#include <facedrive/io/obj_sequence.h>

#include <cstdio>

#include <facedrive/mesh/obj_reader.h>

namespace fd {

Result<ObjSequenceWriter> ObjSequenceWriter::open(const std::string& folder, const Eigen::MatrixX3i& triangles) {
    auto writer = AtomicFolderWriter::open(folder, "an OBJ sequence");
    if (!writer) return writer.error();
    return ObjSequenceWriter(std::move(*writer), triangles);
}

Result<void> ObjSequenceWriter::write(const float* positions, int vertexCount) {
    Eigen::MatrixX3d v(vertexCount, 3);
    for (int i = 0; i < vertexCount; ++i) v.row(i) << positions[3 * i], positions[3 * i + 1], positions[3 * i + 2];
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.obj", m_frame++);
    return m_folder.write(name, formatObj(v, m_triangles));
}

Result<void> ObjSequenceWriter::finish() { return m_folder.commit(); }

}  // namespace fd
