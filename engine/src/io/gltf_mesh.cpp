#include <facedrive/io/gltf_mesh.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>

#include <Eigen/Geometry>
#include <tiny_gltf.h>

#include <facedrive/core/quoted_text.h>

#include "gltf_preparation.h"

namespace fd {
namespace {

Error gltfError(const std::string& path, const std::string& problem) { return makeError(ErrorCode::InvalidInput, path + ": " + problem); }

/// facedrive reads geometry only: images are not decoded.
bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) { return true; }

/// One component of an accessor as a double, dequantised as KHR_mesh_quantization says.
double component(const unsigned char* p, int type, bool normalized) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: {
            float f;
            std::memcpy(&f, p, 4);
            return f;
        }
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            const double c = *reinterpret_cast<const int8_t*>(p);
            return normalized ? std::max(c / 127.0, -1.0) : c;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? *p / 255.0 : *p;
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            int16_t s;
            std::memcpy(&s, p, 2);
            return normalized ? std::max(s / 32767.0, -1.0) : s;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            uint16_t s;
            std::memcpy(&s, p, 2);
            return normalized ? s / 65535.0 : s;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
            uint32_t u;
            std::memcpy(&u, p, 4);
            return u;
        }
        default: return std::nan("");
    }
}

/// Reads `count` x `columns` values from buffer view `view` at `offset` (stride: the
/// view's, else packed).
/// Where `count` elements of `columns` components of `type` lie in buffer view `view` at
/// `offset`: the first byte, the stride and a component's size.
struct ViewSpan {
    const unsigned char* first = nullptr;
    size_t stride = 0;
    int componentSize = 0;
};

/// The span of the elements, once they are checked to fit: before anything is allocated for them.
Result<ViewSpan> checkView(const tinygltf::Model& model, int view, size_t offset, size_t count, int columns, int type, const std::string& what,
                           const std::string& path) {
    const int size = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(type));
    if (size <= 0) return gltfError(path, what + ": component type " + std::to_string(type) + " is not a glTF one");
    if (view < 0 || view >= static_cast<int>(model.bufferViews.size()))
        return gltfError(path, what + ": buffer view " + std::to_string(view) + " does not exist");
    const tinygltf::BufferView& bv = model.bufferViews[view];
    if (bv.buffer < 0 || bv.buffer >= static_cast<int>(model.buffers.size())) return gltfError(path, what + ": its buffer view names no buffer");
    const std::vector<unsigned char>& data = model.buffers[bv.buffer].data;
    const size_t available = data.size();
    const size_t element = static_cast<size_t>(size) * columns, stride = bv.byteStride ? bv.byteStride : element;
    if (count > 0 && (bv.byteOffset > available || bv.byteLength > available - bv.byteOffset || offset > bv.byteLength ||
                      (count - 1) > (bv.byteLength - offset) / stride || (count - 1) * stride + element > bv.byteLength - offset))
        return gltfError(path, what + ": " + std::to_string(count) + " elements do not fit in buffer view " + std::to_string(view));
    return ViewSpan{count > 0 ? data.data() + bv.byteOffset + offset : nullptr, stride, size};
}

Result<void> readView(const tinygltf::Model& model, int view, size_t offset, size_t count, int columns, int type, bool normalized, const std::string& what,
                      const std::string& path, const std::function<void(size_t row, int column, double value)>& put) {
    auto span = checkView(model, view, offset, count, columns, type, what, path);
    if (!span) return span.error();
    for (size_t r = 0; r < count; ++r)
        for (int c = 0; c < columns; ++c) put(r, c, component(span->first + r * span->stride + static_cast<size_t>(c) * span->componentSize, type, normalized));
    return {};
}

/// An accessor as count x columns doubles; sparse accessors applied.
Result<Eigen::MatrixXd> readAccessor(const tinygltf::Model& model, int index, int columns, const std::string& what, const std::string& path) {
    if (index < 0 || index >= static_cast<int>(model.accessors.size()))
        return gltfError(path, what + ": accessor " + std::to_string(index) + " does not exist");
    const tinygltf::Accessor& a = model.accessors[index];
    const int have = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type));
    if (have != columns)
        return gltfError(path, what + ": accessor " + std::to_string(index) + " has " + std::to_string(have) + " components, not " + std::to_string(columns));
    // The count against the bytes that could hold it, before the matrix is made: a sparse
    // accessor without a view is zeros, but no file holds more of them than it has bytes.
    if (a.bufferView >= 0) {
        if (auto fits = checkView(model, a.bufferView, a.byteOffset, a.count, columns, a.componentType, what, path); !fits) return fits.error();
    } else {
        size_t bytes = 0;
        for (const tinygltf::Buffer& b : model.buffers) bytes += b.data.size();
        if (a.count > bytes + 1024)
            return gltfError(path,
                             what + ": accessor " + std::to_string(index) + " claims " + std::to_string(a.count) + " elements and no buffer view holds them");
    }
    Eigen::MatrixXd values = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(a.count), columns);
    const auto put = [&](size_t r, int c, double v) { values(static_cast<Eigen::Index>(r), c) = v; };
    if (a.bufferView >= 0)
        if (auto read = readView(model, a.bufferView, a.byteOffset, a.count, columns, a.componentType, a.normalized, what, path, put); !read)
            return read.error();
    if (a.sparse.isSparse) {
        const size_t n = static_cast<size_t>(std::max(a.sparse.count, 0));
        if (auto fits = checkView(model, a.sparse.indices.bufferView, static_cast<size_t>(a.sparse.indices.byteOffset), n, 1, a.sparse.indices.componentType,
                                  what + " (sparse indices)", path);
            !fits)
            return fits.error();
        std::vector<size_t> rows(n);
        auto indices = readView(model, a.sparse.indices.bufferView, static_cast<size_t>(a.sparse.indices.byteOffset), n, 1, a.sparse.indices.componentType,
                                false, what + " (sparse indices)", path, [&](size_t r, int, double v) { rows[r] = static_cast<size_t>(v); });
        if (!indices) return indices.error();
        for (size_t r : rows)
            if (r >= a.count)
                return gltfError(path, what + ": a sparse index (" + std::to_string(r) + ") past the accessor's " + std::to_string(a.count) + " elements");
        auto sparse = readView(model, a.sparse.values.bufferView, static_cast<size_t>(a.sparse.values.byteOffset), n, columns, a.componentType, a.normalized,
                               what + " (sparse values)", path, [&](size_t r, int c, double v) { values(static_cast<Eigen::Index>(rows[r]), c) = v; });
        if (!sparse) return sparse.error();
    }
    if (!values.allFinite()) return gltfError(path, what + ": accessor " + std::to_string(index) + " holds a value that is not finite");
    return values;
}

Eigen::Matrix4d localTransform(const tinygltf::Node& node) {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    if (node.matrix.size() == 16) {
        for (int i = 0; i < 16; ++i) m(i % 4, i / 4) = node.matrix[i];  // column-major
        return m;
    }
    Eigen::Affine3d t = Eigen::Affine3d::Identity();
    if (node.translation.size() == 3) t.translate(Eigen::Vector3d(node.translation[0], node.translation[1], node.translation[2]));
    if (node.rotation.size() == 4) t.rotate(Eigen::Quaterniond(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]).normalized());
    if (node.scale.size() == 3) t.scale(Eigen::Vector3d(node.scale[0], node.scale[1], node.scale[2]));
    return t.matrix();
}

struct MeshInstance {
    int node = -1;
    Eigen::Matrix4d world = Eigen::Matrix4d::Identity();
};

/// The first node showing each mesh, in the scene's order, with its world transform.
std::map<int, MeshInstance> meshInstances(const tinygltf::Model& model) {
    std::map<int, MeshInstance> found;
    const std::function<void(int, const Eigen::Matrix4d&, int)> visit = [&](int n, const Eigen::Matrix4d& parent, int depth) {
        if (n < 0 || n >= static_cast<int>(model.nodes.size()) || depth > 64) return;  // a cycle is not a tree
        const tinygltf::Node& node = model.nodes[n];
        const Eigen::Matrix4d world = parent * localTransform(node);
        if (node.mesh >= 0 && node.mesh < static_cast<int>(model.meshes.size()) && !found.count(node.mesh)) found[node.mesh] = {n, world};
        for (int child : node.children) visit(child, world, depth + 1);
    };
    std::vector<int> roots;
    const int scene = model.defaultScene >= 0 ? model.defaultScene : 0;
    if (scene < static_cast<int>(model.scenes.size())) roots = model.scenes[scene].nodes;
    else
        for (int n = 0; n < static_cast<int>(model.nodes.size()); ++n) roots.push_back(n);
    for (int r : roots) visit(r, Eigen::Matrix4d::Identity(), 0);
    return found;
}

size_t vertexCountOf(const tinygltf::Model& model, const tinygltf::Mesh& mesh) {
    size_t count = 0;
    for (const tinygltf::Primitive& p : mesh.primitives) {
        const auto at = p.attributes.find("POSITION");
        if ((p.mode == TINYGLTF_MODE_TRIANGLES || p.mode == -1) && at != p.attributes.end() && at->second >= 0 &&
            at->second < static_cast<int>(model.accessors.size()))
            count += model.accessors[at->second].count;
    }
    return count;
}

/// The weights animation of `node`, from the first animation that has one.
Result<std::optional<MorphWeightAnimation>> weightAnimation(const tinygltf::Model& model, int node, size_t targets, const std::string& path) {
    for (const tinygltf::Animation& animation : model.animations)
        for (const tinygltf::AnimationChannel& channel : animation.channels) {
            if (channel.target_node != node || channel.target_path != "weights") continue;
            if (channel.sampler < 0 || channel.sampler >= static_cast<int>(animation.samplers.size()))
                return gltfError(path, "animation " + quote(animation.name) + " names a sampler it does not have");
            const tinygltf::AnimationSampler& sampler = animation.samplers[channel.sampler];
            auto times = readAccessor(model, sampler.input, 1, "the weights animation's times", path);
            if (!times) return times.error();
            auto values = readAccessor(model, sampler.output, 1, "the weights animation's values", path);
            if (!values) return values.error();
            const bool cubic = sampler.interpolation == "CUBICSPLINE";
            const size_t keys = static_cast<size_t>(times->rows()), perKey = targets * (cubic ? 3 : 1);
            if (static_cast<size_t>(values->rows()) != keys * perKey)
                return gltfError(path, "the weights animation has " + std::to_string(values->rows()) + " values for " + std::to_string(keys) + " keys of " +
                                           std::to_string(targets) + " targets");
            MorphWeightAnimation out;
            out.name = animation.name;
            out.weights.resize(static_cast<Eigen::Index>(keys), static_cast<Eigen::Index>(targets));
            for (size_t k = 0; k < keys; ++k) {
                out.times.push_back((*times)(static_cast<Eigen::Index>(k), 0));
                if (k > 0 && !(out.times[k] >= out.times[k - 1])) return gltfError(path, "the weights animation's times decrease at key " + std::to_string(k));
                for (size_t t = 0; t < targets; ++t)  // cubic splines: in-tangents, values, out-tangents
                    out.weights(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(t)) =
                        (*values)(static_cast<Eigen::Index>(k * perKey + (cubic ? targets : 0) + t), 0);
            }
            return std::optional<MorphWeightAnimation>(std::move(out));
        }
    return std::optional<MorphWeightAnimation>();
}

}  // namespace

bool isGltfPath(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext == ".glb" || ext == ".gltf";
}

Result<GltfMesh> readGltfMesh(const std::string& path) {
    auto prepared = prepareGltf(path);
    if (!prepared) return prepared.error();
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(&skipImage, nullptr);
    tinygltf::Model model;
    std::string err, warn;
    const std::string folder = std::filesystem::path(path).parent_path().string();
    const bool loaded =
        prepared->binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(prepared->bytes.data()),
                                                       static_cast<unsigned int>(prepared->bytes.size()), folder)
                         : loader.LoadASCIIFromString(&model, &err, &warn, prepared->bytes.data(), static_cast<unsigned int>(prepared->bytes.size()), folder);
    if (!loaded) return gltfError(path, "tinygltf: " + printable(err.substr(0, err.find('\n'))));
    for (const std::string& required : model.extensionsRequired)
        if (required != "KHR_mesh_quantization" && required != "KHR_materials_variants")
            return gltfError(path, "it requires the extension " + quote(required) + ", which facedrive does not read");

    const std::map<int, MeshInstance> instances = meshInstances(model);
    int chosen = -1;
    size_t best = 0;
    bool bestHasTargets = false;
    for (const auto& [index, instance] : instances) {
        const tinygltf::Mesh& m = model.meshes[index];
        const bool targets = !m.primitives.empty() && !m.primitives[0].targets.empty();
        const size_t vertices = vertexCountOf(model, m);
        if (vertices > 0 && ((targets && !bestHasTargets) || (targets == bestHasTargets && vertices > best)))
            chosen = index, best = vertices, bestHasTargets = targets;
    }
    if (chosen < 0) return gltfError(path, "no mesh with triangles in its scene");
    const tinygltf::Mesh& source = model.meshes[chosen];
    const MeshInstance& instance = instances.at(chosen);
    const Eigen::Matrix3d linear = instance.world.topLeftCorner<3, 3>();
    const Eigen::Vector3d offset = instance.world.topRightCorner<3, 1>();

    GltfMesh out;
    out.name = !model.nodes[instance.node].name.empty() ? model.nodes[instance.node].name : source.name;
    size_t targetCount = SIZE_MAX;
    std::vector<Eigen::Vector3d> positions;
    std::vector<Eigen::Vector2d> uvs;  // NaN for a primitive without TEXCOORD_0
    bool anyUvs = false;
    std::vector<Eigen::Vector3i> triangles;
    std::vector<std::vector<Eigen::Vector3d>> deltas;
    for (size_t p = 0; p < source.primitives.size(); ++p) {
        const tinygltf::Primitive& primitive = source.primitives[p];
        if (primitive.mode != TINYGLTF_MODE_TRIANGLES && primitive.mode != -1) continue;  // points and lines carry no surface
        const std::string what = "mesh " + quote(out.name) + " primitive " + std::to_string(p);
        const auto at = primitive.attributes.find("POSITION");
        if (at == primitive.attributes.end()) continue;
        auto position = readAccessor(model, at->second, 3, what + " POSITION", path);
        if (!position) return position.error();
        const int first = static_cast<int>(positions.size()), count = static_cast<int>(position->rows());
        for (int v = 0; v < count; ++v) positions.push_back(linear * position->row(v).transpose() + offset);
        if (const auto tc = primitive.attributes.find("TEXCOORD_0"); tc != primitive.attributes.end()) {
            auto uv = readAccessor(model, tc->second, 2, what + " TEXCOORD_0", path);
            if (!uv) return uv.error();
            if (uv->rows() != count)
                return gltfError(path, what + " TEXCOORD_0 has " + std::to_string(uv->rows()) + " coordinates for " + std::to_string(count) + " vertices");
            for (int v = 0; v < count; ++v) uvs.push_back(uv->row(v).transpose());
            anyUvs = true;
        } else {
            uvs.resize(positions.size(), Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN()));
        }
        if (primitive.indices >= 0) {
            auto indices = readAccessor(model, primitive.indices, 1, what + " indices", path);
            if (!indices) return indices.error();
            if (indices->rows() % 3) return gltfError(path, what + ": " + std::to_string(indices->rows()) + " indices are not whole triangles");
            for (Eigen::Index t = 0; t + 2 < indices->rows(); t += 3) {
                Eigen::Vector3i tri;
                for (int c = 0; c < 3; ++c) {
                    const double i = (*indices)(t + c, 0);
                    if (!(i >= 0 && i < count))
                        return gltfError(path, what + ": index " + std::to_string(i) + " past its " + std::to_string(count) + " vertices");
                    tri[c] = first + static_cast<int>(i);
                }
                triangles.push_back(tri);
            }
        } else {
            for (int t = 0; t + 2 < count; t += 3) triangles.push_back(Eigen::Vector3i(first + t, first + t + 1, first + t + 2));
        }
        if (targetCount == SIZE_MAX) targetCount = primitive.targets.size(), deltas.resize(targetCount);
        if (primitive.targets.size() != targetCount)
            return gltfError(
                path, what + " has " + std::to_string(primitive.targets.size()) + " morph targets, the mesh's first primitive " + std::to_string(targetCount));
        for (size_t k = 0; k < targetCount; ++k) {
            const auto delta = primitive.targets[k].find("POSITION");
            if (delta == primitive.targets[k].end()) {
                deltas[k].resize(positions.size(), Eigen::Vector3d::Zero());  // a target that leaves this primitive still
                continue;
            }
            auto values = readAccessor(model, delta->second, 3, what + " target " + std::to_string(k) + " POSITION", path);
            if (!values) return values.error();
            if (values->rows() != count)
                return gltfError(path, what + " target " + std::to_string(k) + " has " + std::to_string(values->rows()) + " deltas for " +
                                           std::to_string(count) + " vertices");
            for (int v = 0; v < count; ++v) deltas[k].push_back(linear * values->row(v).transpose());
        }
    }
    if (triangles.empty()) return gltfError(path, "mesh " + quote(out.name) + " has no triangles");
    out.mesh.vertices.resize(static_cast<Eigen::Index>(positions.size()), 3);
    for (size_t v = 0; v < positions.size(); ++v) out.mesh.vertices.row(static_cast<Eigen::Index>(v)) = positions[v].transpose();
    out.mesh.triangles.resize(static_cast<Eigen::Index>(triangles.size()), 3);
    for (size_t t = 0; t < triangles.size(); ++t) out.mesh.triangles.row(static_cast<Eigen::Index>(t)) = triangles[t].transpose();
    if (anyUvs) {
        out.uvs.resize(static_cast<Eigen::Index>(uvs.size()), 2);
        for (size_t v = 0; v < uvs.size(); ++v) out.uvs.row(static_cast<Eigen::Index>(v)) = uvs[v].transpose();
    }

    std::vector<std::string> names;
    if (source.extras.IsObject() && source.extras.Has("targetNames") && source.extras.Get("targetNames").IsArray()) {
        const tinygltf::Value& list = source.extras.Get("targetNames");
        for (size_t k = 0; k < list.ArrayLen(); ++k)
            names.push_back(list.Get(static_cast<int>(k)).IsString() ? list.Get(static_cast<int>(k)).Get<std::string>() : "");
    }
    for (size_t k = 0; k < deltas.size(); ++k) {
        out.targetNames.push_back(k < names.size() && !names[k].empty() ? names[k] : "target" + std::to_string(k));
        Eigen::MatrixX3d d(static_cast<Eigen::Index>(positions.size()), 3);
        for (size_t v = 0; v < positions.size(); ++v) d.row(static_cast<Eigen::Index>(v)) = deltas[k][v].transpose();
        out.targets.push_back(std::move(d));
    }
    auto animation = weightAnimation(model, instance.node, deltas.size(), path);
    if (!animation) return animation.error();
    out.animation = std::move(*animation);
    return out;
}

}  // namespace fd
