#pragma once
/// \file obj_sequence.h
/// An animation as a folder of OBJ files, frame_0000.obj, frame_0001.obj, ...

#include <string>

#include <facedrive/core/atomic_file.h>
#include <facedrive/core/result.h>
#include <facedrive/runtime/mesh.h>

namespace fd {

/// Writes frames into `folder` through an AtomicFolderWriter: it appears on finish(),
/// complete, or not at all. `folder` must not exist or be empty. Vertex order is the mesh's.
class ObjSequenceWriter {
public:
    static Result<ObjSequenceWriter> open(const std::string& folder, const Eigen::MatrixX3i& triangles);
    /// Writes the next frame (#V x 3 floats).
    Result<void> write(const float* positions, int vertexCount);
    Result<void> finish();

private:
    ObjSequenceWriter(AtomicFolderWriter folder, const Eigen::MatrixX3i& triangles) : m_folder(std::move(folder)), m_triangles(triangles) {}
    AtomicFolderWriter m_folder;
    Eigen::MatrixX3i m_triangles;
    int m_frame = 0;
};

}  // namespace fd
