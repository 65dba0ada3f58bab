#include <facedrive/io/rig_loading.h>

#include <chrono>

#include <facedrive/core/file_reading.h>
#include <facedrive/io/blendshape_files.h>
#include <facedrive/io/mesh_file.h>

namespace fd {

Result<Rig> buildRigFromFile(const RigFile& file, const RigOptions& options) {
    auto mesh = readMeshFile(file.meshPath);
    if (!mesh) return mesh.error();
    std::optional<BlendshapeSet> basis;
    if (!file.blendshapesPath.empty()) {
        auto read = readBlendshapes(file.blendshapesPath, *mesh);
        if (!read) return read.error();
        basis = std::move(*read);
    }
    auto rig = Rig::build(*mesh, file.features, options, basis ? &*basis : nullptr);
    if (!rig) return prefixed(rig.error(), file.path + ": ");
    return rig;
}

Result<void> checkSameMesh(const RigRuntime& runtime, const Mesh& mesh, const std::string& rigName, const std::string& meshName) {
    const Mesh& baked = runtime.mesh;
    const std::string prefix = rigName + " was baked for another mesh than " + meshName + ": ";
    if (mesh.vertexCount() != baked.vertexCount())
        return makeError(ErrorCode::InvalidInput, prefix + std::to_string(mesh.vertexCount()) + " vertices against " + std::to_string(baked.vertexCount()));
    if (mesh.triangleCount() != baked.triangleCount())
        return makeError(ErrorCode::InvalidInput,
                         prefix + std::to_string(mesh.triangleCount()) + " triangles against " + std::to_string(baked.triangleCount()));
    for (int v = 0; v < mesh.vertexCount(); ++v)
        if (mesh.vertices.row(v) != baked.vertices.row(v)) return makeError(ErrorCode::InvalidInput, prefix + "vertex " + std::to_string(v) + " is elsewhere");
    for (int f = 0; f < mesh.triangleCount(); ++f)
        if (mesh.triangles.row(f) != baked.triangles.row(f))
            return makeError(ErrorCode::InvalidInput, prefix + "triangle " + std::to_string(f) + " joins other vertices");
    return {};
}

Result<std::variant<RigFile, BakedRig>> readRigOrBakedRig(const std::string& path) {
    auto bytes = readWholeFile(path, "a rig file");
    if (!bytes) return bytes.error();
    if (looksLikeBakedRig(*bytes)) {
        auto baked = parseBakedRig(*bytes, path);
        if (!baked) return baked.error();
        return std::variant<RigFile, BakedRig>(std::move(*baked));
    }
    auto file = parseRigFile(*bytes, path);
    if (!file) return file.error();
    return std::variant<RigFile, BakedRig>(std::move(*file));
}

Result<std::pair<RigFile, Mesh>> loadRigMesh(const std::string& path) {
    auto read = readRigOrBakedRig(path);
    if (!read) return read.error();
    if (auto* baked = std::get_if<BakedRig>(&*read)) return std::pair{std::move(baked->file), std::move(baked->runtime.mesh)};
    RigFile& file = std::get<RigFile>(*read);
    auto mesh = readMeshFile(file.meshPath);
    if (!mesh) return mesh.error();
    return std::pair{std::move(file), std::move(*mesh)};
}

Result<LoadedRig> loadRig(const std::string& path, const RigOptions& options, const std::string& meshPath) {
    const auto start = std::chrono::steady_clock::now();
    auto read = readRigOrBakedRig(path);
    if (!read) return read.error();
    LoadedRig loaded;
    if (auto* baked = std::get_if<BakedRig>(&*read)) {
        if (!meshPath.empty()) {
            auto mesh = readMeshFile(meshPath);
            if (!mesh) return mesh.error();
            if (auto same = checkSameMesh(baked->runtime, *mesh, path, meshPath); !same) return same.error();
        }
        loaded.file = std::move(baked->file);
        loaded.runtime = std::move(baked->runtime);
        loaded.bakedWith = std::move(baked->precompute);
    } else {
        RigFile& file = std::get<RigFile>(*read);
        if (!meshPath.empty()) file.meshPath = meshPath;
        auto rig = buildRigFromFile(file, options);
        if (!rig) return rig.error();
        loaded.file = std::move(file);
        loaded.runtime = std::move(rig->runtime);
        loaded.precompute = rig->timings;
    }
    loaded.loadSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return loaded;
}

}  // namespace fd
