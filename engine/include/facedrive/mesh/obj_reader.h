#pragma once
/// \file obj_reader.h
/// Wavefront OBJ reading that keeps vertex order and count exactly.

#include <string>
#include <vector>

#include <facedrive/core/result.h>
#include <facedrive/runtime/mesh.h>

namespace fd {

/// Where each vertex and triangle came from, so checks can name file and line.
struct MeshSourceMap {
    std::string file;
    std::vector<int> vertexLine;    ///< #V, 1-based line of each `v`
    std::vector<int> triangleLine;  ///< #F, 1-based line of the `f` each triangle came from
};

/// A parsed OBJ: the mesh plus the line of every element.
struct ObjFile {
    Mesh mesh;
    MeshSourceMap source;
};

/// Reads `v` and `f` records (polygons fan-triangulated; `v`, `v/vt`, `v//vn`,
/// `v/vt/vn` and negative indices); other records are ignored. Vertex i of the file is
/// row i of the mesh. Errors name file, line and problem: unreadable file, bad number,
/// non-finite coordinate, index out of range, face with fewer than 3 vertices, no faces.
Result<ObjFile> readObj(const std::string& path);

/// Parses OBJ text already in memory; `name` is used in error messages.
Result<ObjFile> parseObj(const std::string& text, const std::string& name);

/// readObj followed by checkMesh: what every command uses to load a mesh.
Result<Mesh> loadMesh(const std::string& path);

/// Writes vertices and triangles as OBJ (1-based indices, full precision).
std::string formatObj(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& triangles);

}  // namespace fd
