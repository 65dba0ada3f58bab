#include <facedrive/io/mesh_file.h>

#include <facedrive/io/gltf_mesh.h>
#include <facedrive/mesh/mesh_check.h>
#include <facedrive/mesh/obj_reader.h>

namespace fd {

Result<Mesh> readMeshFile(const std::string& path) {
    if (!isGltfPath(path)) return loadMesh(path);
    auto gltf = readGltfMesh(path);
    if (!gltf) return gltf.error();
    if (auto checked = checkMesh(gltf->mesh); !checked) return prefixed(checked.error(), path + " (mesh " + gltf->name + "): ");
    return std::move(gltf->mesh);
}

}  // namespace fd
