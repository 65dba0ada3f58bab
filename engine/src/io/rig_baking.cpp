#include <facedrive/io/rig_baking.h>

#include <chrono>

#include <facedrive/core/atomic_file.h>
#include <facedrive/io/rig_loading.h>
#include <facedrive/runtime/baked_rig.h>

namespace fd {

Result<BakeReport> bakeRig(const std::string& rigPath, const std::string& meshPath, const PrecomputeSettings& settings, const std::string& methodText,
                           const std::string& outPath, std::function<void(const PrecomputeProgress&)> progress) {
    auto methods = parseMethodList(methodText);
    if (!methods) return methods.error();
    if (auto checked = checkPrecomputeSettings(settings); !checked) return checked.error();
    auto read = readRigOrBakedRig(rigPath);
    if (!read) return read.error();
    RigFile* file = std::get_if<RigFile>(&*read);
    if (!file) return makeError(ErrorCode::InvalidInput, rigPath + " is baked already (a bake takes a rig file, JSON)");
    if (!meshPath.empty()) file->meshPath = meshPath;
    for (DeformationMethod m : *methods)
        if (usesBlendshapes(m) && file->blendshapesPath.empty() && methodText != "all")
            return makeOptionError(ErrorCode::InvalidInput, "method",
                                   rigPath + " names no blendshapes for method " + methodName(m) + " (its rig file needs a \"blendshapes\" entry)");
    if (file->blendshapesPath.empty()) std::erase_if(*methods, [](DeformationMethod m) { return usesBlendshapes(m); });  // all: those it has
    RigOptions options = rigOptions(settings, *methods);
    options.progress = std::move(progress);
    auto rig = buildRigFromFile(*file, options);
    if (!rig) return rig.error();
    BakeReport report;
    report.precompute = precomputeText(settings, *methods, *rig);
    report.timings = rig->timings;
    report.vertices = rig->runtime.mesh.vertexCount();
    report.features = rig->runtime.featureCount();
    report.blendshapes = rig->runtime.blendshapes.shapeCount();
    const auto start = std::chrono::steady_clock::now();
    const std::string baked = formatBakedRig(*file, rig->runtime, report.precompute);
    if (auto written = writeFileAtomically(outPath, baked); !written) return written.error();
    report.bytes = baked.size();
    report.writeSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return report;
}

}  // namespace fd
