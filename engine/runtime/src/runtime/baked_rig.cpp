#include <facedrive/runtime/baked_rig.h>

#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <vector>

#include <facedrive/core/atomic_file.h>
#include <facedrive/core/file_reading.h>
#include <facedrive/core/quoted_text.h>
#include <facedrive/core/units.h>

namespace fd {
namespace {

static_assert(std::endian::native == std::endian::little, "baked rigs are read and written by memcpy on little-endian hosts");

// PNG's trick: a high byte and a CR LF, so that text-mode transfers are caught.
constexpr char kMagic[8] = {'\x89', 'F', 'D', 'R', 'I', 'G', '\r', '\n'};
constexpr size_t kHeaderBytes = 16, kDirectoryEntryBytes = 32, kNameBytes = 16, kChecksumBytes = 4;
constexpr uint32_t kMaxSections = 64;

enum class ElementType : uint32_t { U8 = 1, I32 = 2, F32 = 3, F64 = 4 };

size_t elementSize(ElementType type) { return type == ElementType::U8 ? 1 : type == ElementType::F64 ? 8 : 4; }
const char* typeName(ElementType type) {
    switch (type) {
        case ElementType::U8: return "bytes";
        case ElementType::I32: return "int32";
        case ElementType::F32: return "float32";
        case ElementType::F64: return "float64";
    }
    return "?";
}
template <class T>
constexpr ElementType typeOf();
template <>
constexpr ElementType typeOf<char>() {
    return ElementType::U8;
}
template <>
constexpr ElementType typeOf<int32_t>() {
    return ElementType::I32;
}
template <>
constexpr ElementType typeOf<float>() {
    return ElementType::F32;
}
template <>
constexpr ElementType typeOf<double>() {
    return ElementType::F64;
}

template <class T>
void appendRaw(std::string& out, const T& value) {
    out.append(reinterpret_cast<const char*>(&value), sizeof(T));
}

uint32_t checksum(std::string_view bytes) {
    return static_cast<uint32_t>(crc32_z(crc32_z(0, nullptr, 0), reinterpret_cast<const Bytef*>(bytes.data()), bytes.size()));
}

// ---- writing ----

class SectionWriter {
public:
    template <class T>
    void add(const char* name, const T* data, size_t count) {
        m_sections.push_back({name, typeOf<T>(), count, std::string(reinterpret_cast<const char*>(data), count * sizeof(T))});
    }
    template <class T>
    void add(const char* name, const std::vector<T>& values) {
        add(name, values.data(), values.size());
    }
    void addText(const char* name, const std::string& text) { add(name, text.data(), text.size()); }
    /// Strings each ended by a NUL.
    void addStrings(const char* name, const std::vector<std::string>& strings) {
        std::string joined;
        for (const auto& s : strings) joined += s + '\0';
        addText(name, joined);
    }
    /// Row-major doubles of an Eigen matrix.
    template <class Matrix>
    void addMatrix(const char* name, const Matrix& m) {
        std::vector<double> rows(static_cast<size_t>(m.rows() * m.cols()));
        for (Eigen::Index r = 0; r < m.rows(); ++r)
            for (Eigen::Index c = 0; c < m.cols(); ++c) rows[static_cast<size_t>(r * m.cols() + c)] = m(r, c);
        add(name, rows);
    }

    std::string finish() const {
        std::string out(kMagic, sizeof kMagic);
        appendRaw(out, kBakedRigVersion);
        appendRaw(out, static_cast<uint32_t>(m_sections.size()));
        for (const Section& s : m_sections) {
            char name[kNameBytes] = {};
            std::memcpy(name, s.name.data(), std::min(s.name.size(), kNameBytes));
            out.append(name, kNameBytes);
            appendRaw(out, static_cast<uint32_t>(s.type));
            appendRaw(out, uint32_t{0});
            appendRaw(out, static_cast<uint64_t>(s.count));
        }
        for (const Section& s : m_sections) {
            out += s.bytes;
            out.append((8 - s.bytes.size() % 8) % 8, '\0');
        }
        appendRaw(out, checksum(out));
        return out;
    }

private:
    struct Section {
        std::string name;
        ElementType type;
        size_t count;
        std::string bytes;
    };
    std::vector<Section> m_sections;
};

// ---- reading ----

class SectionReader {
public:
    static Result<SectionReader> parse(std::string_view bytes, const std::string& name) {
        SectionReader r;
        r.m_name = name;
        if (bytes.size() < sizeof kMagic || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
            return r.fail("not a baked rig (no .fdrig magic number at the start)");
        if (bytes.size() < kHeaderBytes + kChecksumBytes) return r.fail("truncated: " + std::to_string(bytes.size()) + " bytes, shorter than the header");
        uint32_t version = 0, sectionCount = 0;
        std::memcpy(&version, bytes.data() + 8, 4);
        std::memcpy(&sectionCount, bytes.data() + 12, 4);
        if (version != kBakedRigVersion)
            return r.fail("format version " + std::to_string(version) + ", this facedrive reads version " + std::to_string(kBakedRigVersion) +
                          " (bake the rig again with this facedrive)");
        if (sectionCount > kMaxSections)
            return r.fail("header claims " + std::to_string(sectionCount) + " sections (at most " + std::to_string(kMaxSections) + ")");
        uint64_t offset = kHeaderBytes + uint64_t{sectionCount} * kDirectoryEntryBytes;
        if (offset + kChecksumBytes > bytes.size()) return r.fail("truncated: the section directory runs past the end of the file");
        struct Entry {
            std::string name;
            ElementType type;
            uint64_t count;
        };
        std::vector<Entry> entries;
        for (uint32_t s = 0; s < sectionCount; ++s) {
            const char* at = bytes.data() + kHeaderBytes + size_t{s} * kDirectoryEntryBytes;
            std::string sectionName(at, strnlen(at, kNameBytes));
            uint32_t type = 0;
            uint64_t count = 0;
            std::memcpy(&type, at + kNameBytes, 4);
            std::memcpy(&count, at + kNameBytes + 8, 8);
            if (type < 1 || type > 4) return r.fail("section " + quote(sectionName) + " has unknown element type " + std::to_string(type));
            entries.push_back({sectionName, static_cast<ElementType>(type), count});
        }
        for (const Entry& e : entries) {
            const uint64_t size = elementSize(e.type);
            if (offset > bytes.size()) return r.fail("truncated: section " + quote(e.name) + " starts past the end of the file");
            if (e.count > (bytes.size() - offset) / size)
                return r.fail("truncated or inconsistent: section " + quote(e.name) + " claims " + std::to_string(e.count) + " " + typeName(e.type) +
                              " values, more than the file holds");
            const uint64_t length = e.count * size;
            if (!r.m_sections.emplace(e.name, Section{e.type, e.count, bytes.substr(offset, length)}).second)
                return r.fail("section " + quote(e.name) + " appears twice");
            offset += (length + 7) / 8 * 8;
        }
        if (offset + kChecksumBytes != bytes.size())
            return r.fail("the sections add up to " + std::to_string(offset + kChecksumBytes) + " bytes, the file has " + std::to_string(bytes.size()) +
                          (offset + kChecksumBytes > bytes.size() ? " (truncated)" : " (trailing bytes)"));
        uint32_t stored = 0;
        std::memcpy(&stored, bytes.data() + offset, 4);
        if (stored != checksum(bytes.substr(0, offset))) return r.fail("checksum mismatch: the file is damaged");
        return r;
    }

    bool has(const std::string& section) const { return m_sections.count(section) > 0; }

    /// The section's values; `expected` (when >= 0) is the count the other sections imply.
    template <class T>
    Result<std::vector<T>> take(const std::string& section, int64_t expected, const std::string& why) {
        auto it = m_sections.find(section);
        if (it == m_sections.end()) return fail("section " + quote(section) + " is missing");
        const Section& s = it->second;
        if (s.type != typeOf<T>()) return fail("section " + quote(section) + " holds " + typeName(s.type) + ", not " + typeName(typeOf<T>()));
        if (expected >= 0 && s.count != static_cast<uint64_t>(expected))
            return fail("section " + quote(section) + " holds " + std::to_string(s.count) + " values, " + why + " need " + std::to_string(expected));
        std::vector<T> values(static_cast<size_t>(s.count));
        if (!values.empty()) std::memcpy(values.data(), s.bytes.data(), s.bytes.size());
        m_taken.insert(section);
        return values;
    }

    Result<std::vector<std::string>> takeStrings(const std::string& section) {
        auto text = take<char>(section, -1, "");
        if (!text) return text.error();
        std::vector<std::string> out;
        if (text->empty()) return out;
        if (text->back() != '\0') return fail("section " + quote(section) + ": strings must each end with a NUL byte");
        size_t start = 0;
        for (size_t i = 0; i < text->size(); ++i)
            if ((*text)[i] == '\0') out.emplace_back(text->data() + start, i - start), start = i + 1;
        return out;
    }

    Result<std::string> takeText(const std::string& section) {
        auto text = take<char>(section, -1, "");
        if (!text) return text.error();
        return std::string(text->begin(), text->end());
    }

    /// Every section was read: an unknown one means a file this version does not know.
    Result<void> checkAllTaken() const {
        for (const auto& [section, _] : m_sections)
            if (!m_taken.count(section)) return fail("unknown section " + quote(section));
        return {};
    }

    Error fail(const std::string& problem) const { return makeError(ErrorCode::InvalidInput, m_name + ": " + problem); }

private:
    struct Section {
        ElementType type;
        uint64_t count;
        std::string_view bytes;
    };
    std::string m_name;
    std::map<std::string, Section> m_sections;
    std::set<std::string> m_taken;
};

template <class Matrix>
Matrix matrixFromRows(const std::vector<double>& values, Eigen::Index rows, Eigen::Index cols) {
    Matrix m(rows, cols);
    for (Eigen::Index r = 0; r < rows; ++r)
        for (Eigen::Index c = 0; c < cols; ++c) m(r, c) = values[static_cast<size_t>(r * cols + c)];
    return m;
}

template <class T>
bool allFinite(const std::vector<T>& values) {
    return std::all_of(values.begin(), values.end(), [](T v) { return std::isfinite(v); });
}

template <class T>
bool allWithin(const std::vector<T>& values, int64_t lowest, int64_t highestExcluded) {
    return std::all_of(values.begin(), values.end(), [&](T v) { return v >= lowest && v < highestExcluded; });
}

// Declares `var` as the value of a Result, or returns its error.
#define FD_TRY_ASSIGN(var, expr)                    \
    auto var##_result = (expr);                     \
    if (!var##_result) return var##_result.error(); \
    auto var = std::move(*var##_result)

}  // namespace

bool looksLikeBakedRig(std::string_view bytes) { return bytes.size() >= sizeof kMagic && std::memcmp(bytes.data(), kMagic, sizeof kMagic) == 0; }

std::string formatBakedRig(const RigFile& file, const RigRuntime& rt, const std::string& precompute) {
    const RigTables& t = rt.tables;
    SectionWriter w;
    w.addText("info.units", file.units);
    std::vector<double> alpha;
    if (file.alpha) alpha.push_back(*file.alpha);
    w.add("info.alpha", alpha);
    w.addStrings("info.stabilize", file.stabilize);
    w.addText("info.mesh_path", file.meshPath);
    w.addText("info.precompute", precompute);
    std::vector<std::string> names;
    std::vector<int32_t> vertices;
    for (const FeaturePoint& f : rt.features) names.push_back(f.name), vertices.push_back(f.vertex);
    w.addStrings("feature.names", names);
    w.add("feature.vertex", vertices);
    w.addMatrix("feature.rest", rt.featureRest);
    w.addMatrix("feature.geodesic", rt.featureGeodesics);
    w.addMatrix("mesh.positions", rt.mesh.vertices);
    std::vector<int32_t> triangles;
    for (Eigen::Index f = 0; f < rt.mesh.triangles.rows(); ++f)
        for (int c = 0; c < 3; ++c) triangles.push_back(rt.mesh.triangles(f, c));
    w.add("mesh.triangles", triangles);
    w.add("rest.positions", t.restPositions);
    w.add("fans.offsets", t.vertexFans.offsets);
    w.add("fans.ring", t.vertexFans.ring);
    w.add("pbw.feature", t.pbwFeature);
    w.add("pbw.weight", t.pbwWeight);
    w.add("rbf.radius2", t.globalRadiusSquared);
    w.addMatrix("rbf.matrix", rt.global.matrix());
    if (rt.grbf) {
        w.add("grbf.distance", t.grbfDistance);
        w.add("grbf.radius2", t.grbfRadiusSquared);
        const int32_t kernel = static_cast<int32_t>(t.grbfKernel);
        w.add("grbf.kernel", &kernel, 1);
        w.addMatrix("grbf.matrix", rt.grbf->matrix());
    }
    if (rt.biharmonicEnergy) {
        w.add("biharm.feature", t.biharmonicFeature);
        w.add("biharm.weight", t.biharmonicWeight);
        w.addMatrix("biharm.energy", rt.biharmonicEnergy->matrix());
    }
    if (!rt.blendshapes.empty()) {
        const auto asInt = [](const std::vector<uint32_t>& v) { return std::vector<int32_t>(v.begin(), v.end()); };
        w.addText("info.blendshapes", file.blendshapesPath);
        w.addStrings("shapes.names", rt.blendshapes.names);
        w.addMatrix("shapes.feature", rt.blendshapes.featureDeltas);
        w.add("shapes.block", asInt(t.blendshapes.blockStart));
        w.add("shapes.entry", asInt(t.blendshapes.entryShape));
        w.add("shapes.delta", t.blendshapes.entryDelta);
    }
    return w.finish();
}

Result<void> writeBakedRig(const std::string& path, const RigFile& file, const RigRuntime& runtime, const std::string& precompute) {
    return writeFileAtomically(path, formatBakedRig(file, runtime, precompute));
}

Result<BakedRig> parseBakedRig(std::string_view bytes, const std::string& name) {
    FD_TRY_ASSIGN(r, SectionReader::parse(bytes, name));
    BakedRig baked;
    baked.file.path = name;
    FD_TRY_ASSIGN(units, r.takeText("info.units"));
    if (!metresPerUnit(units)) return r.fail("units " + quote(units) + " (mm, cm or m)");
    baked.file.units = units;
    FD_TRY_ASSIGN(alpha, r.take<double>("info.alpha", -1, ""));
    if (alpha.size() > 1 || (alpha.size() == 1 && !(alpha[0] >= 0.0 && alpha[0] <= 1.0))) return r.fail("section 'info.alpha': one value in [0, 1] or none");
    if (!alpha.empty()) baked.file.alpha = alpha[0];
    FD_TRY_ASSIGN(stabilize, r.takeStrings("info.stabilize"));
    baked.file.stabilize = std::move(stabilize);
    FD_TRY_ASSIGN(meshPath, r.takeText("info.mesh_path"));
    baked.file.meshPath = std::move(meshPath);
    FD_TRY_ASSIGN(precompute, r.takeText("info.precompute"));
    baked.precompute = std::move(precompute);

    RigRuntime& rt = baked.runtime;
    FD_TRY_ASSIGN(names, r.takeStrings("feature.names"));
    const int64_t n = static_cast<int64_t>(names.size());
    if (n < 2) return r.fail(std::to_string(n) + " features (a rig needs at least 2)");
    if (n > kMaxGpuFeatures) return r.fail(std::to_string(n) + " features, over the " + std::to_string(kMaxGpuFeatures) + " the GPU evaluator takes");
    std::set<std::string> distinct(names.begin(), names.end());
    if (static_cast<int64_t>(distinct.size()) != n) return r.fail("feature names repeat");
    if (distinct.count("")) return r.fail("a feature has an empty name");
    FD_TRY_ASSIGN(positions, r.take<double>("mesh.positions", -1, ""));
    if (positions.size() % 3 != 0 || positions.size() < 9)
        return r.fail("section 'mesh.positions' holds " + std::to_string(positions.size()) + " values, not 3 per vertex");
    const int64_t nv = static_cast<int64_t>(positions.size() / 3);
    if (nv > (int64_t{1} << 30)) return r.fail(std::to_string(nv) + " vertices, too many");
    if (!allFinite(positions)) return r.fail("mesh positions are not all finite");
    FD_TRY_ASSIGN(triangles, r.take<int32_t>("mesh.triangles", -1, ""));
    if (triangles.empty() || triangles.size() % 3 != 0)
        return r.fail("section 'mesh.triangles' holds " + std::to_string(triangles.size()) + " values, not 3 per triangle");
    if (!allWithin(triangles, 0, nv)) return r.fail("a triangle names a vertex out of range (the mesh has " + std::to_string(nv) + ")");
    rt.mesh.vertices = matrixFromRows<Eigen::MatrixX3d>(positions, nv, 3);
    rt.mesh.triangles.resize(static_cast<Eigen::Index>(triangles.size() / 3), 3);
    for (Eigen::Index f = 0; f < rt.mesh.triangles.rows(); ++f)
        for (int c = 0; c < 3; ++c) rt.mesh.triangles(f, c) = triangles[static_cast<size_t>(3 * f + c)];

    FD_TRY_ASSIGN(vertices, r.take<int32_t>("feature.vertex", n, "the feature names"));
    if (!allWithin(vertices, 0, nv)) return r.fail("a feature sits on a vertex out of range (the mesh has " + std::to_string(nv) + ")");
    for (int64_t i = 0; i < n; ++i) rt.features.push_back({names[i], vertices[i]});
    FD_TRY_ASSIGN(featureRest, r.take<double>("feature.rest", 3 * n, "3 x the features"));
    FD_TRY_ASSIGN(featureGeodesics, r.take<double>("feature.geodesic", n * n, "the features squared"));
    if (!allFinite(featureRest)) return r.fail("feature rest positions are not all finite");
    rt.featureRest = matrixFromRows<Eigen::MatrixX3d>(featureRest, n, 3);
    rt.featureGeodesics = matrixFromRows<Eigen::MatrixXd>(featureGeodesics, n, n);

    RigTables& t = rt.tables;
    t.vertexCount = static_cast<int>(nv);
    t.featureCount = static_cast<int>(n);
    const std::string perVertex3 = "3 x the " + std::to_string(nv) + " vertices", perFeature = "the " + std::to_string(n) + " features";
    FD_TRY_ASSIGN(rest, r.take<float>("rest.positions", 3 * nv, perVertex3));
    if (!allFinite(rest)) return r.fail("rest positions are not all finite");
    t.restPositions = std::move(rest);
    fillPaddedRest(t);
    for (Eigen::Index i = 0; i < rt.featureRest.rows(); ++i)  // as the precompute makes it: its float copy
        for (int c = 0; c < 3; ++c) t.featureRest.push_back(static_cast<float>(rt.featureRest(i, c)));
    FD_TRY_ASSIGN(offsets, r.take<int32_t>("fans.offsets", nv + 1, "the vertices + 1"));
    FD_TRY_ASSIGN(ring, r.take<int32_t>("fans.ring", -1, ""));
    if (offsets.front() != 0 || offsets.back() != static_cast<int32_t>(ring.size()) || !std::is_sorted(offsets.begin(), offsets.end()))
        return r.fail("normal fans: offsets do not run from 0 up to the ring's size");
    if (!allWithin(ring, -1, nv)) return r.fail("normal fans: a ring entry names a vertex out of range");
    t.vertexFans.offsets = std::move(offsets);
    t.vertexFans.ring = std::move(ring);
    FD_TRY_ASSIGN(pbwFeature, r.take<int32_t>("pbw.feature", 3 * nv, perVertex3));
    FD_TRY_ASSIGN(pbwWeight, r.take<float>("pbw.weight", 3 * nv, perVertex3));
    if (!allWithin(pbwFeature, -1, n)) return r.fail("PBW table names a feature out of range");
    if (!allFinite(pbwWeight)) return r.fail("PBW weights are not all finite");
    t.pbwFeature = std::move(pbwFeature);
    t.pbwWeight = std::move(pbwWeight);
    FD_TRY_ASSIGN(radius2, r.take<float>("rbf.radius2", n, perFeature));
    FD_TRY_ASSIGN(globalMatrix, r.take<double>("rbf.matrix", n * n, perFeature + " squared"));
    if (!allFinite(radius2) || !allFinite(globalMatrix)) return r.fail("the global RBF system is not all finite");
    t.globalRadiusSquared = std::move(radius2);
    rt.global = SubsetSolver(matrixFromRows<Eigen::MatrixXd>(globalMatrix, n, n));

    if (r.has("grbf.distance") || r.has("grbf.radius2") || r.has("grbf.kernel") || r.has("grbf.matrix")) {
        FD_TRY_ASSIGN(distance, r.take<float>("grbf.distance", nv * n, "the vertices x the features"));
        FD_TRY_ASSIGN(grbfRadius2, r.take<float>("grbf.radius2", n, perFeature));
        FD_TRY_ASSIGN(kernel, r.take<int32_t>("grbf.kernel", 1, "one kernel"));
        FD_TRY_ASSIGN(grbfMatrix, r.take<double>("grbf.matrix", n * n, perFeature + " squared"));
        if (kernel[0] != static_cast<int32_t>(RadialKernel::Multiquadric) && kernel[0] != static_cast<int32_t>(RadialKernel::InverseMultiquadric))
            return r.fail("unknown GRBF kernel " + std::to_string(kernel[0]));
        if (!allFinite(distance) || !allFinite(grbfRadius2) || !allFinite(grbfMatrix)) return r.fail("the GRBF tables are not all finite");
        t.grbfDistance = std::move(distance);
        t.grbfRadiusSquared = std::move(grbfRadius2);
        t.grbfKernel = static_cast<RadialKernel>(kernel[0]);
        rt.grbf = SubsetSolver(matrixFromRows<Eigen::MatrixXd>(grbfMatrix, n, n));
    }
    if (r.has("biharm.feature") || r.has("biharm.weight") || r.has("biharm.energy")) {
        const int64_t slots = nv * kBiharmonicWeightsPerVertex;
        const std::string why = std::to_string(kBiharmonicWeightsPerVertex) + " x the vertices";
        FD_TRY_ASSIGN(feature, r.take<int32_t>("biharm.feature", slots, why));
        FD_TRY_ASSIGN(weight, r.take<float>("biharm.weight", slots, why));
        FD_TRY_ASSIGN(energy, r.take<double>("biharm.energy", n * n, perFeature + " squared"));
        if (!allWithin(feature, 0, n)) return r.fail("biharmonic table names a feature out of range");
        if (!allFinite(weight) || !allFinite(energy)) return r.fail("the biharmonic tables are not all finite");
        t.biharmonicFeature = std::move(feature);
        t.biharmonicWeight = std::move(weight);
        rt.biharmonicEnergy = SubsetSolver(matrixFromRows<Eigen::MatrixXd>(energy, n, n));
    }
    if (r.has("shapes.names") || r.has("shapes.feature") || r.has("shapes.block") || r.has("shapes.entry") || r.has("shapes.delta") ||
        r.has("info.blendshapes")) {
        FD_TRY_ASSIGN(basisPath, r.takeText("info.blendshapes"));
        baked.file.blendshapesPath = std::move(basisPath);
        FD_TRY_ASSIGN(shapeNames, r.takeStrings("shapes.names"));
        const int64_t K = static_cast<int64_t>(shapeNames.size());
        std::set<std::string> unique(shapeNames.begin(), shapeNames.end());
        if (K == 0 || static_cast<int64_t>(unique.size()) != K || unique.count("")) return r.fail("blendshape names: none, repeated or empty");
        FD_TRY_ASSIGN(featureDeltas, r.take<double>("shapes.feature", 3 * n * K, "3 x the features x the shapes"));
        const int64_t blocks = (nv + kBlendshapeBlock - 1) / kBlendshapeBlock;
        FD_TRY_ASSIGN(blockStart, r.take<int32_t>("shapes.block", blocks + 1, "the vertices' blocks + 1"));
        FD_TRY_ASSIGN(entryShape, r.take<int32_t>("shapes.entry", -1, ""));
        const int64_t entries = static_cast<int64_t>(entryShape.size());
        FD_TRY_ASSIGN(entryDelta, r.take<float>("shapes.delta", entries * 3 * kBlendshapeBlock, "3 x 64 floats per entry"));
        if (blockStart.front() != 0 || blockStart.back() != entries || !std::is_sorted(blockStart.begin(), blockStart.end()))
            return r.fail("blendshape blocks: the first entries do not run from 0 up to the entries' count");
        if (!allWithin(entryShape, 0, K)) return r.fail("the blendshape table names a shape out of range");
        if (!allFinite(featureDeltas) || !allFinite(entryDelta)) return r.fail("the blendshapes are not all finite");
        rt.blendshapes.names = std::move(shapeNames);
        rt.blendshapes.featureDeltas = matrixFromRows<Eigen::MatrixXd>(featureDeltas, 3 * n, K);
        rt.blendshapes.finish();
        t.blendshapes.shapeCount = static_cast<int>(K);
        t.blendshapes.blockStart.assign(blockStart.begin(), blockStart.end());
        t.blendshapes.entryShape.assign(entryShape.begin(), entryShape.end());
        t.blendshapes.entryDelta = std::move(entryDelta);
    }
    if (auto all = r.checkAllTaken(); !all) return all.error();
    return baked;
}

#undef FD_TRY_ASSIGN

Result<BakedRig> readBakedRig(const std::string& path) {
    auto bytes = readWholeFile(path, "a baked rig");
    if (!bytes) return bytes.error();
    return parseBakedRig(*bytes, path);
}

}  // namespace fd
