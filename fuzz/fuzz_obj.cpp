// libFuzzer harness: the OBJ reader and the mesh checks every command runs after it.
#include <cstddef>
#include <cstdint>

#include <facedrive/mesh/mesh_check.h>
#include <facedrive/mesh/obj_reader.h>
#include "fuzz_invariants.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const auto obj = fd::parseObj(std::string(reinterpret_cast<const char*>(data), size), fd::fuzz::kName);
    fd::fuzz::checkError(obj);
    if (!obj.ok()) return 0;
    const fd::Mesh& mesh = obj->mesh;
    if (!mesh.vertices.allFinite()) fd::fuzz::broken("finite vertices", "");
    if (mesh.triangles.size() && (mesh.triangles.minCoeff() < 0 || mesh.triangles.maxCoeff() >= mesh.vertexCount()))
        fd::fuzz::broken("triangle indices in range", "");
    fd::fuzz::checkError(fd::checkMesh(mesh, &obj->source));
    return 0;
}
