#include "gltf_preparation.h"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <vector>

#include <meshoptimizer.h>
#include <nlohmann/json.hpp>

#include <facedrive/core/file_reading.h>
#include <facedrive/core/quoted_text.h>

namespace fd {
namespace {

using nlohmann::json;

constexpr uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr uint32_t kJsonChunk = 0x4E4F534A, kBinChunk = 0x004E4942;

uint32_t readU32(const std::string& bytes, size_t at) {
    uint32_t v = 0;
    std::memcpy(&v, bytes.data() + at, 4);
    return v;
}

void appendU32(std::string& out, uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); }

Error gltfError(const std::string& path, const std::string& problem) { return makeError(ErrorCode::InvalidInput, path + ": " + problem); }

/// A GLB's JSON text and BIN chunk.
struct GlbChunks {
    std::string json, bin;
    bool hasBin = false;
};

Result<GlbChunks> splitGlb(const std::string& bytes, const std::string& path) {
    if (bytes.size() < 20 || readU32(bytes, 0) != kGlbMagic) return gltfError(path, "not a binary glTF file (no 'glTF' magic number)");
    if (readU32(bytes, 4) != 2) return gltfError(path, "binary glTF version " + std::to_string(readU32(bytes, 4)) + " (facedrive reads version 2)");
    const size_t length = readU32(bytes, 8);
    if (length > bytes.size())
        return gltfError(path, "the file is shorter (" + std::to_string(bytes.size()) + " bytes) than its header says (" + std::to_string(length) + ")");
    GlbChunks chunks;
    size_t at = 12;
    for (int chunk = 0; at + 8 <= length; ++chunk) {
        const size_t size = readU32(bytes, at), type = readU32(bytes, at + 4);
        if (size > length - at - 8) return gltfError(path, "chunk " + std::to_string(chunk) + " runs past the end of the file");
        if (chunk == 0 && type != kJsonChunk) return gltfError(path, "the first chunk is not JSON");
        if (chunk == 0) chunks.json = bytes.substr(at + 8, size);
        else if (type == kBinChunk && !chunks.hasBin) chunks.bin = bytes.substr(at + 8, size), chunks.hasBin = true;
        at += 8 + ((size + 3) & ~size_t(3));
    }
    if (chunks.json.empty()) return gltfError(path, "no JSON chunk");
    return chunks;
}

std::string makeGlb(const std::string& jsonText, const std::string& bin) {
    std::string text = jsonText;
    while (text.size() % 4) text += ' ';
    std::string data = bin;
    while (data.size() % 4) data += '\0';
    std::string out;
    appendU32(out, kGlbMagic);
    appendU32(out, 2);
    appendU32(out, static_cast<uint32_t>(12 + 8 + text.size() + (data.empty() ? 0 : 8 + data.size())));
    appendU32(out, static_cast<uint32_t>(text.size()));
    appendU32(out, kJsonChunk);
    out += text;
    if (!data.empty()) {
        appendU32(out, static_cast<uint32_t>(data.size()));
        appendU32(out, kBinChunk);
        out += data;
    }
    return out;
}

/// Images, textures and samplers set aside, and the materials' references to them.
void setTexturesAside(json& j) {
    for (const char* key : {"images", "textures", "samplers"}) j.erase(key);
    const std::function<void(json&)> dropTextureRefs = [&](json& node) {
        if (!node.is_object()) return;
        for (auto it = node.begin(); it != node.end();) {
            const std::string& key = it.key();
            if (key.size() >= 7 && key.compare(key.size() - 7, 7, "Texture") == 0) it = node.erase(it);
            else dropTextureRefs(*it++);
        }
    };
    if (j.contains("materials") && j["materials"].is_array())
        for (json& m : j["materials"]) dropTextureRefs(m);
}

bool usesExtension(const json& j, const char* name) {
    if (!j.contains("extensionsUsed") || !j["extensionsUsed"].is_array()) return false;
    for (const json& e : j["extensionsUsed"])
        if (e.is_string() && e.get<std::string>() == name) return true;
    return false;
}

void dropExtension(json& j, const char* name) {
    for (const char* list : {"extensionsUsed", "extensionsRequired"}) {
        if (!j.contains(list) || !j[list].is_array()) continue;
        json kept = json::array();
        for (const json& e : j[list])
            if (!(e.is_string() && e.get<std::string>() == name)) kept.push_back(e);
        j[list] = kept;
    }
}

size_t sizeField(const json& o, const char* key, size_t fallback) { return o.contains(key) && o[key].is_number_unsigned() ? o[key].get<size_t>() : fallback; }

/// Every buffer view rewritten into one buffer: EXT_meshopt_compression views decoded,
/// the others copied. `bufferBytes(i)` gives buffer i's bytes.
Result<std::string> decodeMeshopt(json& j, const std::vector<std::string>& buffers, const std::string& path) {
    if (!j.contains("bufferViews") || !j["bufferViews"].is_array()) return gltfError(path, "EXT_meshopt_compression is used, yet there are no buffer views");
    std::string out;
    for (size_t v = 0; v < j["bufferViews"].size(); ++v) {
        json& view = j["bufferViews"][v];
        const std::string where = "buffer view " + std::to_string(v);
        const bool compressed = view.contains("extensions") && view["extensions"].contains("EXT_meshopt_compression");
        const json& from = compressed ? view["extensions"]["EXT_meshopt_compression"] : view;
        const size_t buffer = sizeField(from, "buffer", SIZE_MAX), offset = sizeField(from, "byteOffset", 0), length = sizeField(from, "byteLength", SIZE_MAX);
        if (buffer >= buffers.size()) return gltfError(path, where + " names buffer " + std::to_string(buffer) + ", which the file does not have");
        const std::string& source = buffers[buffer];
        if (length == SIZE_MAX || offset > source.size() || length > source.size() - offset)
            return gltfError(path, where + ": bytes " + std::to_string(offset) + " + " + std::to_string(length) + " lie outside its buffer (" +
                                       std::to_string(source.size()) + " bytes)");
        while (out.size() % 16) out += '\0';
        const size_t at = out.size();
        if (!compressed) {
            out.append(source, offset, length);
        } else {
            const size_t count = sizeField(from, "count", 0), stride = sizeField(from, "byteStride", 0);
            const std::string mode = from.value("mode", std::string()), filter = from.value("filter", std::string("NONE"));
            if (count == 0 || stride == 0 || stride > 256 || count > (size_t(1) << 30) / stride)
                return gltfError(path, where + ": EXT_meshopt_compression count " + std::to_string(count) + " and byteStride " + std::to_string(stride) +
                                           " are not a buffer view facedrive can decode");
            std::vector<unsigned char> decoded(count * stride);
            const auto* src = reinterpret_cast<const unsigned char*>(source.data() + offset);
            int rc = -1;
            if (mode == "ATTRIBUTES" && stride % 4 == 0) rc = meshopt_decodeVertexBuffer(decoded.data(), count, stride, src, length);
            else if (mode == "TRIANGLES" && (stride == 2 || stride == 4) && count % 3 == 0)
                rc = meshopt_decodeIndexBuffer(decoded.data(), count, stride, src, length);
            else if (mode == "INDICES" && (stride == 2 || stride == 4)) rc = meshopt_decodeIndexSequence(decoded.data(), count, stride, src, length);
            else
                return gltfError(path, where + ": EXT_meshopt_compression mode " + quote(mode) + " with byteStride " + std::to_string(stride) +
                                           " is not one facedrive decodes");
            if (rc != 0) return gltfError(path, where + ": its EXT_meshopt_compression data do not decode (meshoptimizer error " + std::to_string(rc) + ")");
            if (filter == "OCTAHEDRAL" && (stride == 4 || stride == 8)) meshopt_decodeFilterOct(decoded.data(), count, stride);
            else if (filter == "QUATERNION" && stride == 8) meshopt_decodeFilterQuat(decoded.data(), count, stride);
            else if (filter == "EXPONENTIAL" && stride % 4 == 0) meshopt_decodeFilterExp(decoded.data(), count, stride);
            else if (filter != "NONE")
                return gltfError(path, where + ": EXT_meshopt_compression filter " + quote(filter) + " with byteStride " + std::to_string(stride) +
                                           " is not one facedrive decodes");
            const size_t declared = sizeField(view, "byteLength", decoded.size());
            decoded.resize(std::max(declared, decoded.size()));
            out.append(reinterpret_cast<const char*>(decoded.data()), decoded.size());
            view["extensions"].erase("EXT_meshopt_compression");
            if (view["extensions"].empty()) view.erase("extensions");
        }
        view["buffer"] = 0;
        view["byteOffset"] = at;
        view["byteLength"] = out.size() - at;
    }
    j["buffers"] = json::array({json{{"byteLength", out.size()}}});
    dropExtension(j, "EXT_meshopt_compression");
    return out;
}

}  // namespace

Result<PreparedGltf> prepareGltf(const std::string& path) {
    auto bytes = readWholeFile(path, "a glTF file");
    if (!bytes) return bytes.error();
    const bool binary = bytes->size() >= 4 && readU32(*bytes, 0) == kGlbMagic;
    GlbChunks chunks;
    if (binary) {
        auto split = splitGlb(*bytes, path);
        if (!split) return split.error();
        chunks = std::move(*split);
    } else {
        chunks.json = std::move(*bytes);
    }
    json j = json::parse(chunks.json, nullptr, false);
    if (j.is_discarded() || !j.is_object()) return gltfError(path, "its JSON does not parse");
    if (!j.contains("asset") || !j["asset"].is_object() || j["asset"].value("version", std::string()).rfind("2.", 0) != 0)
        return gltfError(path, "not a glTF 2.0 file (asset.version)");
    setTexturesAside(j);
    dropExtension(j, "KHR_texture_basisu");  // textures are not read
    if (!usesExtension(j, "EXT_meshopt_compression")) return PreparedGltf{binary ? makeGlb(j.dump(), chunks.bin) : j.dump(), binary};

    // Every buffer's bytes: the BIN chunk, a file beside the glTF, or none (a fallback).
    std::vector<std::string> buffers;
    const std::filesystem::path folder = std::filesystem::path(path).parent_path();
    if (j.contains("buffers") && j["buffers"].is_array())
        for (size_t b = 0; b < j["buffers"].size(); ++b) {
            const json& buffer = j["buffers"][b];
            const std::string uri = buffer.value("uri", std::string());
            if (uri.empty()) {
                const bool fallback = buffer.contains("extensions") && buffer["extensions"].contains("EXT_meshopt_compression");
                buffers.push_back(binary && b == 0 && !fallback ? chunks.bin : std::string());
            } else if (uri.rfind("data:", 0) == 0) {
                return gltfError(path, "buffer " + std::to_string(b) + " is a data URI beside EXT_meshopt_compression, which facedrive does not read");
            } else {
                auto file = readWholeFile((folder / uri).string(), "a glTF buffer");
                if (!file) return file.error();
                buffers.push_back(std::move(*file));
            }
        }
    auto combined = decodeMeshopt(j, buffers, path);
    if (!combined) return combined.error();
    return PreparedGltf{makeGlb(j.dump(), *combined), true};
}

}  // namespace fd
