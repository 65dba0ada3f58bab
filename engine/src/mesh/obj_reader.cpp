#include <facedrive/mesh/obj_reader.h>

#include <cmath>
#include <sstream>

#include <facedrive/core/file_reading.h>
#include <facedrive/core/quoted_text.h>
#include <facedrive/core/text_parse.h>
#include <facedrive/mesh/mesh_check.h>

namespace fd {
namespace {

Error objError(const std::string& name, int line, const std::string& problem) {
    return makeError(ErrorCode::InvalidInput, placeOf(name, line) + ": " + problem);
}

}  // namespace

Result<ObjFile> parseObj(const std::string& text, const std::string& name) {
    std::vector<Eigen::Vector3d> positions;
    std::vector<Eigen::Vector3i> triangles;
    ObjFile obj;
    obj.source.file = name;

    std::istringstream stream(text);
    std::string lineText;
    int line = 0;
    // Face indices are resolved after all vertices are known, so keep the raw ones.
    struct RawFace {
        std::vector<int> indices;
        int line;
        int vertexCountAtLine;
    };
    std::vector<RawFace> faces;
    while (std::getline(stream, lineText)) {
        ++line;
        const std::string_view content = trim(std::string_view(lineText).substr(0, lineText.find('#')));
        if (content.empty()) continue;
        const auto tokens = splitWhitespace(content);
        if (tokens[0] == "v") {
            if (tokens.size() < 4) return objError(name, line, "vertex needs 3 coordinates, found " + std::to_string(tokens.size() - 1));
            Eigen::Vector3d p;
            for (int c = 0; c < 3; ++c) {
                if (!parseDouble(tokens[c + 1], p[c])) return objError(name, line, "invalid vertex coordinate " + quote(tokens[c + 1]));
                if (!std::isfinite(p[c])) return objError(name, line, "non-finite vertex coordinate " + quote(tokens[c + 1]));
            }
            positions.push_back(p);
            obj.source.vertexLine.push_back(line);
        } else if (tokens[0] == "f") {
            if (tokens.size() < 4) return objError(name, line, "face needs at least 3 vertices, found " + std::to_string(tokens.size() - 1));
            RawFace face{{}, line, static_cast<int>(positions.size())};
            for (size_t t = 1; t < tokens.size(); ++t) {
                const std::string_view first = tokens[t].substr(0, tokens[t].find('/'));
                int index = 0;
                if (!parseInt(first, index) || index == 0) return objError(name, line, "invalid face index " + quote(tokens[t]));
                face.indices.push_back(index);
            }
            faces.push_back(std::move(face));
        }
        // vt, vn, g, o, s, usemtl, mtllib, l, p: not needed for deformation.
    }
    const int vertexCount = static_cast<int>(positions.size());
    for (const RawFace& face : faces) {
        std::vector<int> resolved;
        for (int index : face.indices) {
            // Negative indices count back from the vertices defined so far.
            const int zeroBased = index > 0 ? index - 1 : face.vertexCountAtLine + index;
            if (zeroBased < 0 || zeroBased >= vertexCount)
                return objError(name, face.line,
                                "face index " + std::to_string(index) + " out of range (file has " + std::to_string(vertexCount) + " vertices)");
            resolved.push_back(zeroBased);
        }
        for (size_t k = 1; k + 1 < resolved.size(); ++k) {
            triangles.emplace_back(resolved[0], resolved[k], resolved[k + 1]);
            obj.source.triangleLine.push_back(face.line);
        }
    }
    if (vertexCount == 0) return makeError(ErrorCode::InvalidInput, name + ": no vertices (empty or not an OBJ file)");
    if (triangles.empty()) return makeError(ErrorCode::InvalidInput, name + ": no faces");

    obj.mesh.vertices.resize(vertexCount, 3);
    for (int v = 0; v < vertexCount; ++v) obj.mesh.vertices.row(v) = positions[v];
    obj.mesh.triangles.resize(static_cast<int>(triangles.size()), 3);
    for (size_t f = 0; f < triangles.size(); ++f) obj.mesh.triangles.row(static_cast<int>(f)) = triangles[f];
    return obj;
}

Result<ObjFile> readObj(const std::string& path) {
    auto bytes = readWholeFile(path, "an OBJ file");
    if (!bytes) return bytes.error();
    return parseObj(*bytes, path);
}

Result<Mesh> loadMesh(const std::string& path) {
    auto obj = readObj(path);
    if (!obj) return obj.error();
    if (auto checked = checkMesh(obj->mesh, &obj->source); !checked) return checked.error();
    return std::move(obj->mesh);
}

std::string formatObj(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& triangles) {
    std::ostringstream out;
    out.precision(17);  // round-trips doubles exactly
    for (int v = 0; v < vertices.rows(); ++v) out << "v " << vertices(v, 0) << ' ' << vertices(v, 1) << ' ' << vertices(v, 2) << '\n';
    for (int f = 0; f < triangles.rows(); ++f) out << "f " << triangles(f, 0) + 1 << ' ' << triangles(f, 1) + 1 << ' ' << triangles(f, 2) + 1 << '\n';
    return out.str();
}

}  // namespace fd
