#include <facedrive/io/gltf_export.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <utility>

#include <Eigen/Cholesky>

#include <nlohmann/json.hpp>

#include <facedrive/core/atomic_file.h>
#include <facedrive/mesh/seams.h>
#include <facedrive/runtime/vertex_normals.h>
#include <facedrive/version.h>

namespace fd {
namespace {

static_assert(std::endian::native == std::endian::little, "glTF's binary chunk is little-endian");

// glTF 2.0 constants.
constexpr int kFloat = 5126, kUnsignedInt = 5125, kArrayBuffer = 34962, kElementArrayBuffer = 34963, kTriangles = 4;

/// The binary chunk and the JSON that indexes it: one buffer view per accessor.
class GlbBuilder {
public:
    /// Appends `count` elements of `type` ("VEC3", "SCALAR") of floats; returns the accessor.
    int addFloats(const std::vector<float>& values, const char* type, int components, int target, bool minMax) {
        const int count = static_cast<int>(values.size()) / components;
        nlohmann::json accessor = {
            {"bufferView", addView(values.data(), values.size() * 4, target)}, {"componentType", kFloat}, {"count", count}, {"type", type}};
        if (minMax) {
            std::vector<float> lo(components, INFINITY), hi(components, -INFINITY);
            for (size_t i = 0; i < values.size(); ++i) {
                lo[i % components] = std::min(lo[i % components], values[i]);
                hi[i % components] = std::max(hi[i % components], values[i]);
            }
            accessor["min"] = lo;
            accessor["max"] = hi;
        }
        m_json["accessors"].push_back(accessor);
        return static_cast<int>(m_json["accessors"].size()) - 1;
    }

    int addIndices(const std::vector<uint32_t>& indices) {
        m_json["accessors"].push_back({{"bufferView", addView(indices.data(), indices.size() * 4, kElementArrayBuffer)},
                                       {"componentType", kUnsignedInt},
                                       {"count", indices.size()},
                                       {"type", "SCALAR"}});
        return static_cast<int>(m_json["accessors"].size()) - 1;
    }

    nlohmann::json& json() { return m_json; }

    /// Header, JSON chunk (padded with spaces), binary chunk (padded with zeros).
    std::string bytes() {
        m_json["buffers"] = nlohmann::json::array({{{"byteLength", m_bin.size()}}});
        std::string text = m_json.dump();
        text.resize((text.size() + 3) / 4 * 4, ' ');
        std::string out;
        const auto put = [&](uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
        put(0x46546C67u);  // "glTF"
        put(2);
        put(static_cast<uint32_t>(12 + 8 + text.size() + 8 + m_bin.size()));
        put(static_cast<uint32_t>(text.size()));
        put(0x4E4F534Au);  // "JSON"
        out += text;
        put(static_cast<uint32_t>(m_bin.size()));
        put(0x004E4942u);  // "BIN\0"
        out += m_bin;
        return out;
    }

private:
    int addView(const void* data, size_t size, int target) {
        nlohmann::json view = {{"buffer", 0}, {"byteOffset", m_bin.size()}, {"byteLength", size}};
        if (target) view["target"] = target;
        m_bin.append(static_cast<const char*>(data), size);
        m_bin.resize((m_bin.size() + 3) / 4 * 4, '\0');
        m_json["bufferViews"].push_back(view);
        return static_cast<int>(m_json["bufferViews"].size()) - 1;
    }

    nlohmann::json m_json = nlohmann::json::object();
    std::string m_bin;
};

/// Unit normals of #V x 3 positions over the welded fans; a vertex without area gets +Z
/// (glTF wants every normal of unit length).
std::vector<float> unitNormals(const std::vector<float>& positions, const VertexFanTable& fans) {
    std::vector<float> normals(positions.size());
    computeVertexNormals(positions.data(), fans, static_cast<int>(positions.size() / 3), normals.data());
    for (size_t v = 0; v < normals.size(); v += 3)
        if (normals[v] == 0.0f && normals[v + 1] == 0.0f && normals[v + 2] == 0.0f) normals[v + 2] = 1.0f;
    return normals;
}

/// Frames handled together by the normal fits (two matrix products per block).
constexpr int kFramesPerBlock = 64;

/// Each block of frames' normals minus the rest normals, as rows (frames x 3V), to `use`.
template <class Use>
void forNormalChanges(const std::vector<std::vector<float>>& frames, const VertexFanTable& fans, const std::vector<float>& rest, Use&& use) {
    const int count = static_cast<int>(frames.size()), width = static_cast<int>(rest.size());
    for (int first = 0; first < count; first += kFramesPerBlock) {
        const int rows = std::min(kFramesPerBlock, count - first);
        Eigen::MatrixXd change(rows, width);
        for (int r = 0; r < rows; ++r) {
            const std::vector<float> n = unitNormals(frames[first + r], fans);
            for (int i = 0; i < width; ++i) change(r, i) = double(n[i]) - rest[i];
        }
        use(first, rows, change);
    }
}

/// Normal targets: the deltas whose sum, with the weights the positions play with, fits
/// every frame's normals best (least squares over the frames). Normals do not move
/// linearly with the positions; this is the closest the file's linear morphing carries.
/// `weights` is frames x targets.
Eigen::MatrixXd fitNormalTargets(const Eigen::MatrixXd& weights, const std::vector<std::vector<float>>& frames, const VertexFanTable& fans,
                                 const std::vector<float>& rest) {
    Eigen::MatrixXd gram = weights.transpose() * weights;
    Eigen::MatrixXd right = Eigen::MatrixXd::Zero(weights.cols(), static_cast<Eigen::Index>(rest.size()));
    forNormalChanges(frames, fans, rest,
                     [&](int first, int rows, const Eigen::MatrixXd& change) { right.noalias() += weights.middleRows(first, rows).transpose() * change; });
    // A little ridge keeps targets that rarely play from taking wild deltas.
    gram.diagonal().array() += 1e-9 * std::max(1.0, gram.diagonal().maxCoeff());
    return gram.ldlt().solve(right);
}

/// 95th percentile, in degrees, of the angle between every frame's normals and the rest
/// normals (first), and the file's: rest + weighted normal targets, normalised (second;
/// the same as the first without targets). One pass over the frames for both.
std::pair<double, double> normalAnglesP95(const Eigen::MatrixXd& weights, const Eigen::MatrixXd* normalTargets, const std::vector<std::vector<float>>& frames,
                                          const VertexFanTable& fans, const std::vector<float>& rest) {
    constexpr int kBinsPerDegree = 20;
    const auto degrees = [](double cosine) {  // NaN where a normal vanishes: the worst
        return std::isnan(cosine) ? 180.0 : std::acos(std::clamp(cosine, -1.0, 1.0)) * 180.0 / std::numbers::pi;
    };
    std::vector<long> restHistogram(180 * kBinsPerDegree + 1, 0), fileHistogram(restHistogram.size(), 0);
    forNormalChanges(frames, fans, rest, [&](int first, int rows, const Eigen::MatrixXd& change) {
        const Eigen::MatrixXd played = normalTargets ? Eigen::MatrixXd(weights.middleRows(first, rows) * *normalTargets) : Eigen::MatrixXd();
        for (int r = 0; r < rows; ++r)
            for (Eigen::Index v = 0; v < change.cols(); v += 3) {
                const Eigen::Vector3d base(rest[v], rest[v + 1], rest[v + 2]);
                const Eigen::Vector3d truth = (base + change.row(r).segment<3>(v).transpose()).normalized();
                const double restAngle = degrees(truth.dot(base));
                ++restHistogram[static_cast<size_t>(std::lround(restAngle * kBinsPerDegree))];
                const double fileAngle = normalTargets ? degrees(truth.dot((base + played.row(r).segment<3>(v).transpose()).normalized())) : restAngle;
                ++fileHistogram[static_cast<size_t>(std::lround(fileAngle * kBinsPerDegree))];
            }
    });
    const auto p95 = [&](const std::vector<long>& histogram) {
        long total = 0, seen = 0;
        for (long count : histogram) total += count;
        for (size_t bin = 0; bin < histogram.size(); ++bin)
            if ((seen += histogram[bin]) >= 0.95 * total) return double(bin) / kBinsPerDegree;
        return 180.0;
    };
    return {p95(restHistogram), p95(fileHistogram)};
}

/// Morph targets as the file holds them: per target its name, its #V x 3 deltas (mesh
/// units) and its weight in every frame, in [0, 1].
struct TargetSet {
    std::vector<std::string> names;
    std::vector<std::vector<float>> deltas;
    std::vector<std::vector<float>> weights;
};

/// Each principal component's two sides of `frames` about `rest` as targets scaled to
/// their extreme excursion, so that weight = coefficient / extreme lies in [0, 1]; a side
/// the animation never takes is left out. Appended to `set`, named `prefix`k+/-.
Result<MorphTargets> addComponents(const std::vector<float>& rest, const std::vector<std::vector<float>>& frames, const MorphTargetOptions& options,
                                   const std::string& prefix, const std::string& name, TargetSet& set) {
    auto morph = compressToMorphTargets(rest, frames, options, name);
    if (!morph) return morph.error();
    const Eigen::MatrixXf& c = morph->coefficients;
    for (Eigen::Index k = 0; k < c.cols(); ++k) {
        const float sides[2] = {c.col(k).maxCoeff(), c.col(k).minCoeff()};
        for (int side = 0; side < 2; ++side) {
            const float extreme = sides[side];
            if (side == 0 ? !(extreme > 0.0f) : !(extreme < 0.0f)) continue;
            std::vector<float> target(morph->targets.cols());
            for (Eigen::Index i = 0; i < morph->targets.cols(); ++i) target[i] = morph->targets(k, i) * extreme;
            std::vector<float> w(static_cast<size_t>(c.rows()));
            for (Eigen::Index t = 0; t < c.rows(); ++t) w[t] = std::clamp(c(t, k) / extreme, 0.0f, 1.0f);
            set.names.push_back(prefix + std::to_string(k) + (side == 0 ? "+" : "-"));
            set.deltas.push_back(std::move(target));
            set.weights.push_back(std::move(w));
        }
    }
    return morph;
}

/// The .glb of `mesh` with `set`'s targets and the animation of their weights; the normal
/// targets fitted to `frames` (each #V x 3, mesh units) where they help.
Result<std::string> assembleGlb(const Mesh& mesh, const std::vector<float>& rest, const TargetSet& set, const std::vector<std::vector<float>>& frames,
                                const GltfExportOptions& options, GltfExportReport& summary) {
    const float metres = static_cast<float>(options.metresPerUnit);
    const int frameCount = static_cast<int>(frames.size());
    GlbBuilder glb;
    nlohmann::json& json = glb.json();
    json["asset"] = {{"version", "2.0"}, {"generator", std::string("facedrive ") + FACEDRIVE_VERSION_STRING}};
    std::vector<float> positions = rest;
    for (float& p : positions) p *= metres;
    const VertexFanTable fans = buildWeldedVertexFans(mesh, findSurfacePoints(mesh));
    const std::vector<float> normals = unitNormals(rest, fans);
    nlohmann::json primitive = {
        {"attributes",
         {{"POSITION", glb.addFloats(positions, "VEC3", 3, kArrayBuffer, true)}, {"NORMAL", glb.addFloats(normals, "VEC3", 3, kArrayBuffer, false)}}},
        {"mode", kTriangles}};
    std::vector<uint32_t> indices;
    indices.reserve(3 * static_cast<size_t>(mesh.triangles.rows()));
    for (Eigen::Index f = 0; f < mesh.triangles.rows(); ++f)
        for (int c = 0; c < 3; ++c) indices.push_back(static_cast<uint32_t>(mesh.triangles(f, c)));
    primitive["indices"] = glb.addIndices(indices);
    for (const std::vector<float>& delta : set.deltas) {
        std::vector<float> target = delta;
        for (float& d : target) d *= metres;
        primitive["targets"].push_back({{"POSITION", glb.addFloats(target, "VEC3", 3, kArrayBuffer, true)}});
    }
    // Normal targets, fitted to the weights the positions play with, and written where
    // they halve the normals' error at least (a linear fit cannot follow normals that flip).
    Eigen::MatrixXd played(frameCount, static_cast<Eigen::Index>(set.weights.size()));
    for (size_t k = 0; k < set.weights.size(); ++k)
        for (int t = 0; t < frameCount; ++t) played(t, static_cast<Eigen::Index>(k)) = set.weights[k][t];
    std::optional<Eigen::MatrixXd> normalTargets;
    if (options.normalTargets && !set.weights.empty()) normalTargets = fitNormalTargets(played, frames, fans, normals);
    const auto [restAngle, fileAngle] = normalAnglesP95(played, normalTargets ? &*normalTargets : nullptr, frames, fans, normals);
    summary.restNormalAngleP95 = summary.normalAngleP95 = restAngle;
    if (normalTargets && fileAngle <= 0.5 * restAngle) {
        summary.normalAngleP95 = fileAngle;
        summary.normalTargets = true;
        for (size_t k = 0; k < set.weights.size(); ++k) {
            const Eigen::VectorXf delta = normalTargets->row(static_cast<Eigen::Index>(k)).transpose().cast<float>();
            primitive["targets"][k]["NORMAL"] = glb.addFloats(std::vector<float>(delta.data(), delta.data() + delta.size()), "VEC3", 3, kArrayBuffer, false);
        }
    }
    nlohmann::json gltfMesh = {{"primitives", nlohmann::json::array({primitive})}};
    if (!set.weights.empty()) {
        gltfMesh["weights"] = std::vector<float>(set.weights.size(), 0.0f);
        gltfMesh["extras"] = {{"targetNames", set.names}};
    }
    json["meshes"] = nlohmann::json::array({gltfMesh});
    json["nodes"] = nlohmann::json::array({{{"mesh", 0}, {"name", "face"}}});
    json["scenes"] = nlohmann::json::array({{{"nodes", {0}}}});
    json["scene"] = 0;
    if (!set.weights.empty() && frameCount > 1) {
        std::vector<float> times(frameCount), output;
        for (int t = 0; t < frameCount; ++t) times[t] = static_cast<float>(t / options.rateHz);
        output.reserve(set.weights.size() * frameCount);
        for (int t = 0; t < frameCount; ++t)
            for (const auto& w : set.weights) output.push_back(w[t]);
        const int input = glb.addFloats(times, "SCALAR", 1, 0, true);
        const int values = glb.addFloats(output, "SCALAR", 1, 0, false);
        json["animations"] = nlohmann::json::array({{{"name", "performance"},
                                                     {"samplers", nlohmann::json::array({{{"input", input}, {"output", values}, {"interpolation", "LINEAR"}}})},
                                                     {"channels", nlohmann::json::array({{{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}}})}}});
    }
    std::string bytes = glb.bytes();
    summary.morphTargets = static_cast<int>(set.weights.size());
    summary.bytes = bytes.size();
    return bytes;
}

Result<std::vector<float>> checkedRest(const Mesh& mesh, const std::vector<std::vector<float>>& frames, const GltfExportOptions& options,
                                       const std::string& name) {
    if (!(options.rateHz > 0.0) || !std::isfinite(options.rateHz))
        return makeError(ErrorCode::InvalidInput, name + ": frame rate " + std::to_string(options.rateHz) + " Hz; it must be positive");
    if (!(options.metresPerUnit > 0.0)) return makeError(ErrorCode::InvalidInput, name + ": the mesh's units must be positive");
    std::vector<float> rest(3 * static_cast<size_t>(mesh.vertexCount()));
    for (int v = 0; v < mesh.vertexCount(); ++v)
        for (int c = 0; c < 3; ++c) rest[3 * v + c] = static_cast<float>(mesh.vertices(v, c));
    for (size_t t = 0; t < frames.size(); ++t)
        if (frames[t].size() != rest.size())
            return makeError(ErrorCode::InvalidInput, name + ": frame " + std::to_string(t) + " has " + std::to_string(frames[t].size() / 3) +
                                                          " vertices, the mesh " + std::to_string(mesh.vertexCount()));
    return rest;
}

}  // namespace

Result<std::string> formatGlb(const Mesh& mesh, const std::vector<std::vector<float>>& frames, const GltfExportOptions& options, const std::string& name,
                              GltfExportReport* report) {
    auto rest = checkedRest(mesh, frames, options, name);
    if (!rest) return rest.error();
    TargetSet set;
    auto morph = addComponents(*rest, frames, options.morph, "component", name, set);
    if (!morph) return morph.error();
    GltfExportReport summary;
    auto bytes = assembleGlb(mesh, *rest, set, frames, options, summary);
    if (!bytes) return bytes.error();
    summary.components = static_cast<int>(morph->coefficients.cols());
    summary.unexplained = morph->unexplained;
    if (report) *report = summary;
    return bytes;
}

Result<std::string> formatGlbWithBlendshapes(const Mesh& mesh, const std::vector<std::vector<float>>& frames, const BlendshapeTable& table,
                                             const std::vector<std::string>& names, const std::vector<std::vector<float>>& weights,
                                             const GltfExportOptions& options, const std::string& name, GltfExportReport* report) {
    const int K = table.shapeCount, V = mesh.vertexCount();
    std::vector<std::vector<float>> deltas(K, std::vector<float>(3 * static_cast<size_t>(V), 0.0f));
    for (size_t b = 0; b + 1 < table.blockStart.size(); ++b)
        for (uint32_t e = table.blockStart[b]; e < table.blockStart[b + 1]; ++e)
            for (int i = 0; i < kBlendshapeBlock && static_cast<int>(b) * kBlendshapeBlock + i < V; ++i)
                for (int c = 0; c < 3; ++c) deltas[table.entryShape[e]][3 * (b * kBlendshapeBlock + i) + c] = table.entryDelta[blendDeltaIndex(e, i, c)];
    return formatGlbWithTargets(mesh, frames, names, std::move(deltas), weights, options, name, report);
}

Result<std::string> formatGlbWithTargets(const Mesh& mesh, const std::vector<std::vector<float>>& frames, const std::vector<std::string>& names,
                                         std::vector<std::vector<float>> deltas, const std::vector<std::vector<float>>& weights,
                                         const GltfExportOptions& options, const std::string& name, GltfExportReport* report) {
    auto rest = checkedRest(mesh, frames, options, name);
    if (!rest) return rest.error();
    const int K = static_cast<int>(names.size());
    if (static_cast<int>(deltas.size()) != K || weights.size() != frames.size())
        return makeError(ErrorCode::InvalidInput,
                         name + ": " + std::to_string(weights.size()) + " frames of weights for " + std::to_string(frames.size()) + " frames");
    TargetSet set;
    set.names = names;
    set.deltas = std::move(deltas);
    set.weights.assign(K, std::vector<float>(frames.size()));
    // What the shapes leave of each frame (the interpolated residual): its principal
    // components as corrective targets, as few as keep what is left under the PCA's limit.
    std::vector<std::vector<float>> left(frames.size(), *rest);
    for (size_t t = 0; t < frames.size(); ++t) {
        if (static_cast<int>(weights[t].size()) != K)
            return makeError(ErrorCode::InvalidInput, name + ": frame " + std::to_string(t) + " has the wrong number of weights");
        std::vector<float>& blend = left[t];
        for (int k = 0; k < K; ++k) {
            set.weights[k][t] = std::clamp(weights[t][k], 0.0f, 1.0f);
            if (set.weights[k][t] != 0.0f)
                for (size_t i = 0; i < blend.size(); ++i) blend[i] += set.weights[k][t] * set.deltas[k][i];
        }
        for (size_t i = 0; i < blend.size(); ++i) blend[i] = (*rest)[i] + (frames[t][i] - blend[i]);
    }
    // The correctives' limit is on the whole motion: what the shapes leave, as a share of it.
    double leftOver = 0.0, motion = 0.0;
    for (size_t t = 0; t < frames.size(); ++t)
        for (size_t i = 0; i < frames[t].size(); ++i) {
            motion += std::pow(double(frames[t][i]) - (*rest)[i], 2);
            leftOver += std::pow(double(left[t][i]) - (*rest)[i], 2);
        }
    const double share = motion > 0 ? std::sqrt(leftOver / motion) : 0.0;
    GltfExportReport summary;
    summary.blendshapeTargets = K;
    summary.unexplained = share;
    if (share > options.morph.maxUnexplained) {
        MorphTargetOptions correctives = options.morph;
        correctives.maxUnexplained = options.morph.maxUnexplained / share;
        auto corrective = addComponents(*rest, left, correctives, "corrective", name, set);
        if (!corrective) return corrective.error();
        summary.components = static_cast<int>(corrective->coefficients.cols());
        summary.unexplained = corrective->unexplained * share;
    }
    auto bytes = assembleGlb(mesh, *rest, set, frames, options, summary);
    if (!bytes) return bytes.error();
    if (report) *report = summary;
    return bytes;
}

Result<GltfExportReport> writeGlb(const Mesh& mesh, const std::vector<std::vector<float>>& frames, const GltfExportOptions& options, const std::string& path) {
    GltfExportReport report;
    auto bytes = formatGlb(mesh, frames, options, path, &report);
    if (!bytes) return bytes.error();
    if (auto written = writeFileAtomically(path, *bytes); !written) return written.error();
    return report;
}

}  // namespace fd
