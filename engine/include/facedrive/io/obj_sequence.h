#pragma once
/// \file obj_sequence.h
/// An animation as a folder of OBJ files, frame_0000.obj, frame_0001.obj, ...

#include <string>

#include <facedrive/core/atomic_file.h>
#include <facedrive/mesh/mesh.h>
#include <facedrive/core/result.h>

namespace fd {

/// Writes frames into a temporary folder beside `folder` and renames it into place on
/// finish(), so the folder appears complete or not at all. `folder` must not exist or
/// be empty. Vertex order is the mesh's.
class ObjSequenceWriter {
public:
    static Result<ObjSequenceWriter> open(const std::string& folder, const Eigen::MatrixX3i& triangles);
    /// Writes the next frame (#V x 3 floats).
    Result<void> write(const float* positions, int vertexCount);
    Result<void> finish();
    ObjSequenceWriter(ObjSequenceWriter&&) noexcept;
    ObjSequenceWriter& operator=(ObjSequenceWriter&&) = delete;
    ~ObjSequenceWriter();

private:
    ObjSequenceWriter(std::string folder, std::string temp, const Eigen::MatrixX3i& triangles);
    std::string m_folder, m_temp;
    Eigen::MatrixX3i m_triangles;
    int m_frame = 0;
    bool m_done = false;
};

}  // namespace fd
