#include <facedrive/io/blendshape_files.h>

#include <algorithm>
#include <filesystem>

#include <facedrive/core/quoted_text.h>
#include <facedrive/io/gltf_mesh.h>
#include <facedrive/mesh/mesh_topology.h>
#include <facedrive/mesh/obj_reader.h>
#include <facedrive/numerics/point_matching.h>

namespace fd {
namespace {

/// Vertices that lie this close (of the mesh's size) are the same vertex.
constexpr double kSameVertex = 1e-4;

Result<BlendshapeSet> fromGltf(const std::string& path, const Mesh& mesh) {
    auto gltf = readGltfMesh(path);
    if (!gltf) return gltf.error();
    if (gltf->targets.empty()) return makeError(ErrorCode::InvalidInput, path + ": mesh " + quote(gltf->name) + " has no morph targets to be a basis");
    BlendshapeSet set;
    set.source = path;
    set.names = gltf->targetNames;
    const double diagonal = boundingBoxDiagonal(mesh.vertices);
    const bool same =
        gltf->mesh.vertexCount() == mesh.vertexCount() && (gltf->mesh.vertices - mesh.vertices).rowwise().norm().maxCoeff() <= kSameVertex * diagonal;
    if (same) {
        set.deltas = std::move(gltf->targets);
        return set;
    }
    auto match = matchPoints(mesh.vertices, gltf->mesh.vertices, kSameVertex, "the mesh against " + path + "'s");
    if (!match)
        return makeError(match.error().code, path + ": its mesh is not this mesh (" + match.error().message + "); a basis must be this head's own shapes");
    const Eigen::Matrix3d turn = match->transform.scale * match->transform.rotation;
    for (const Eigen::MatrixX3d& target : gltf->targets) {
        Eigen::MatrixX3d d(mesh.vertexCount(), 3);
        for (int v = 0; v < mesh.vertexCount(); ++v) d.row(v) = (turn * target.row(match->sourceOf[v]).transpose()).transpose();
        set.deltas.push_back(std::move(d));
    }
    return set;
}

Result<BlendshapeSet> fromObjFolder(const std::string& path, const Mesh& mesh) {
    std::vector<std::filesystem::path> files;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(path, ec)) {
        std::string ext = entry.path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        if (entry.is_regular_file() && ext == ".obj") files.push_back(entry.path());
    }
    if (ec) return makeError(ErrorCode::IoError, path + ": cannot list the folder (" + ec.message() + ")");
    if (files.empty()) return makeError(ErrorCode::InvalidInput, path + ": no .obj shapes in the folder");
    std::sort(files.begin(), files.end());
    BlendshapeSet set;
    set.source = path;
    for (const auto& file : files) {
        auto obj = readObj(file.string());
        if (!obj) return obj.error();
        if (obj->mesh.vertexCount() != mesh.vertexCount())
            return makeError(ErrorCode::InvalidInput, file.string() + ": " + std::to_string(obj->mesh.vertexCount()) + " vertices, the mesh has " +
                                                          std::to_string(mesh.vertexCount()) + " (a shape is the mesh's vertices, moved, in its order)");
        set.names.push_back(file.stem().string());
        set.deltas.push_back(obj->mesh.vertices - mesh.vertices);
    }
    return set;
}

}  // namespace

Result<BlendshapeSet> readBlendshapes(const std::string& path, const Mesh& mesh) {
    if (std::filesystem::is_directory(path)) return fromObjFolder(path, mesh);
    if (isGltfPath(path)) return fromGltf(path, mesh);
    return makeError(ErrorCode::InvalidInput, path + ": a basis is a glTF file with morph targets (.glb, .gltf) or a folder of OBJ shapes");
}

}  // namespace fd
