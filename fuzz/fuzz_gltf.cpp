// libFuzzer harness: the glTF reader (meshes, morph targets, their animation; .glb and .gltf,
// EXT_meshopt_compression and KHR_mesh_quantization) on arbitrary bytes, through a file as
// users give it: every basis, mesh and template read goes through it.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include <facedrive/io/gltf_mesh.h>
#include "fuzz_invariants.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const bool binary = size >= 4 && std::string(reinterpret_cast<const char*>(data), 4) == "glTF";
    const std::string path = (std::filesystem::temp_directory_path() / ("fuzz-input-" + std::to_string(::getpid()) + (binary ? ".glb" : ".gltf"))).string();
    if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
        std::fwrite(data, 1, size, f);
        std::fclose(f);
    } else {
        return 0;
    }
    const auto result = fd::readGltfMesh(path);
    std::remove(path.c_str());
    if (!result.ok()) {
        if (result.error().message.find("fuzz-input-") == std::string::npos) fd::fuzz::broken("errors name the file", result.error().message);
        return 0;
    }
    const fd::GltfMesh& g = *result;
    const Eigen::Index nv = g.mesh.vertices.rows();
    if (!g.mesh.vertices.allFinite()) fd::fuzz::broken("finite positions", g.name);
    for (Eigen::Index t = 0; t < g.mesh.triangles.rows(); ++t)
        for (int c = 0; c < 3; ++c)
            if (g.mesh.triangles(t, c) < 0 || g.mesh.triangles(t, c) >= nv) fd::fuzz::broken("triangles index the vertices", std::to_string(t));
    if (g.targets.size() != g.targetNames.size()) fd::fuzz::broken("a name per target", g.name);
    for (const auto& d : g.targets)
        if (d.rows() != nv || !d.allFinite()) fd::fuzz::broken("finite deltas, one per vertex", g.name);
    if (g.uvs.rows() != 0 && g.uvs.rows() != nv) fd::fuzz::broken("a UV per vertex or none", g.name);
    if (g.animation && (g.animation->weights.rows() != static_cast<Eigen::Index>(g.animation->times.size()) ||
                        g.animation->weights.cols() != static_cast<Eigen::Index>(g.targets.size())))
        fd::fuzz::broken("a weight per key and target", g.name);
    return 0;
}
