#include <facedrive/io/rig_file.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <vector>

#include <nlohmann/json.hpp>

#include <facedrive/core/file_reading.h>

#include <facedrive/core/quoted_text.h>

namespace fd {
namespace {

Error rigError(const std::string& path, const std::string& problem) { return makeError(ErrorCode::InvalidInput, path + ": " + problem); }

}  // namespace

Result<RigFile> parseRigFile(const std::string& text, const std::string& path) {
    nlohmann::ordered_json json;
    // JSON parsers keep one of two equal keys silently; a rig names each feature once.
    std::vector<std::set<std::string>> openObjects;
    std::string duplicateKey;
    const auto findDuplicates = [&](int, nlohmann::ordered_json::parse_event_t event, nlohmann::ordered_json& parsed) {
        using Event = nlohmann::ordered_json::parse_event_t;
        if (event == Event::object_start) openObjects.emplace_back();
        else if (event == Event::object_end && !openObjects.empty()) openObjects.pop_back();
        else if (event == Event::key && !openObjects.empty() && !openObjects.back().insert(parsed.get<std::string>()).second && duplicateKey.empty())
            duplicateKey = parsed.get<std::string>();
        return true;
    };
    try {
        json = nlohmann::ordered_json::parse(text, findDuplicates);
    } catch (const nlohmann::json::parse_error& e) {
        const size_t upTo = std::min(text.size(), e.byte > 0 ? e.byte - 1 : 0);
        const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(upTo), '\n'));
        return rigError(path + ":" + std::to_string(line), "invalid JSON: " + std::string(e.what()));
    } catch (const nlohmann::json::exception& e) {  // e.g. a number too large for a double
        return rigError(path, "invalid JSON: " + std::string(e.what()));
    }
    if (!duplicateKey.empty()) {
        const std::string quoted = "\"" + duplicateKey + "\"";
        const size_t second = text.find(quoted, text.find(quoted) + 1);
        const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(std::min(second, text.size())), '\n'));
        return rigError(path + ":" + std::to_string(line), "duplicate key " + quoted + " (each feature and setting once)");
    }
    if (!json.is_object()) return rigError(path, "top level must be a JSON object");
    RigFile rig;
    rig.path = path;

    if (!json.contains("mesh") || !json["mesh"].is_string()) return rigError(path, "\"mesh\" must be a string (path of the mesh file)");
    const std::filesystem::path meshPath = json["mesh"].get<std::string>();
    rig.meshPath = meshPath.is_absolute() ? meshPath.string() : (std::filesystem::path(path).parent_path() / meshPath).string();
    if (json.contains("blendshapes")) {
        if (!json["blendshapes"].is_string() || json["blendshapes"].get<std::string>().empty())
            return rigError(path, "\"blendshapes\" must be a string (a glTF file with morph targets, or a folder of OBJ shapes)");
        const std::filesystem::path basis = json["blendshapes"].get<std::string>();
        rig.blendshapesPath = basis.is_absolute() ? basis.string() : (std::filesystem::path(path).parent_path() / basis).string();
    }

    if (json.contains("units")) {
        if (!json["units"].is_string() || !metresPerUnit(json["units"].get<std::string>())) return rigError(path, "\"units\" must be \"mm\", \"cm\" or \"m\"");
        rig.units = json["units"].get<std::string>();
    }
    if (!json.contains("features") || !json["features"].is_object() || json["features"].empty())
        return rigError(path, "\"features\" must be a non-empty object of name: vertex index");
    for (const auto& [name, value] : json["features"].items()) {
        if (name.empty()) return rigError(path, "a feature with an empty name (each feature needs the label its marker has)");
        if (!value.is_number_integer() || value.get<long long>() < 0 || value.get<long long>() > 0x7fffffff)
            return rigError(path, "feature " + quote(name) + ": vertex index must be a non-negative integer (0-based), got " + value.dump());
        rig.features.push_back({name, static_cast<int>(value.get<long long>())});
    }
    if (json.contains("stabilize")) {
        if (!json["stabilize"].is_array()) return rigError(path, "\"stabilize\" must be an array of marker labels");
        for (const auto& name : json["stabilize"]) {
            if (!name.is_string()) return rigError(path, "\"stabilize\" entries must be strings, got " + name.dump());
            const std::string label = name.get<std::string>();
            if (label.empty() || std::find(rig.stabilize.begin(), rig.stabilize.end(), label) != rig.stabilize.end())
                return rigError(path, "\"stabilize\" names " + quote(label) + (label.empty() ? ", an empty label" : " twice"));
            rig.stabilize.push_back(label);
        }
    }
    if (json.contains("alpha")) {
        if (!json["alpha"].is_number() || json["alpha"].get<double>() < 0.0 || json["alpha"].get<double>() > 1.0)
            return rigError(path, "\"alpha\" must be a number in [0, 1]");
        rig.alpha = json["alpha"].get<double>();
    }
    return rig;
}

Result<RigFile> readRigFile(const std::string& path) {
    auto bytes = readWholeFile(path, "a rig file");
    if (!bytes) return bytes.error();
    return parseRigFile(*bytes, path);
}

std::string formatRigFile(const RigFile& rig, const std::string& meshPathAsWritten, const std::string& blendshapesPathAsWritten) {
    nlohmann::ordered_json json;
    json["mesh"] = meshPathAsWritten;
    if (!blendshapesPathAsWritten.empty()) json["blendshapes"] = blendshapesPathAsWritten;
    json["units"] = rig.units;
    json["features"] = nlohmann::ordered_json::object();
    for (const FeaturePoint& f : rig.features) json["features"][f.name] = f.vertex;
    json["stabilize"] = rig.stabilize;
    if (rig.alpha) json["alpha"] = *rig.alpha;
    return json.dump(1) + "\n";
}

}  // namespace fd
