#include "rig_input.h"

#include <sstream>

#include <facedrive/core/quoted_text.h>
#include "precompute_progress.h"

namespace fd::cli {

void addRigInputOptions(CLI::App* app, std::string& rig, std::string& mesh, bool optional) {
    auto* option = app->add_option("--rig", rig, "The rig: a rig file (JSON, precomputed now) or a baked rig (.fdrig from `facedrive bake`)");
    if (!optional) option->required();
    app->add_option("--mesh", mesh, "The rig's mesh (OBJ): replaces a rig file's; a baked rig checks it is the mesh it was baked for");
}

Result<LoadedRig> loadRigInput(const std::string& rig, const std::string& mesh, const DeformationArgs& args, const std::vector<DeformationMethod>& methods) {
    if (auto checked = checkPrecomputeSettings(args.precompute); !checked) return checked.error();
    RigOptions options = rigOptions(args.precompute, methods);
    options.progress = terminalProgress();
    auto loaded = loadRig(rig, options, mesh);
    if (!loaded) return loaded.error();
    if (loaded->bakedWith) {
        if (!args.precomputeGiven.empty())
            return makeError(ErrorCode::InvalidInput, rig + " is a baked rig: " + args.precomputeGiven.front() +
                                                          " is an option of the precompute, which it ran with " + *loaded->bakedWith +
                                                          " (bake it again to change that)");
        for (DeformationMethod m : methods)
            if (!loaded->runtime.supports(m) && !(usesBlendshapes(m) && loaded->runtime.blendshapes.empty()))  // no basis: said when solved
                return makeError(ErrorCode::Unsupported, rig + " was baked without the tables of method " + methodName(m) + " (baked with " +
                                                             *loaded->bakedWith + "; bake again with --method " + methodName(m) + ")");
    }
    return loaded;
}

std::string rigSourceText(const LoadedRig& rig) {
    std::ostringstream out;
    if (rig.precompute) {
        const RigTimings& t = *rig.precompute;
        out << "precompute: ";
        if (t.coarsen > 0) out << "simplified copy (" << t.solvedPoints << " points) " << t.coarsen << " s, ";
        out << "geodesics " << t.geodesics << " s, PBW " << t.pbw << " s, RBF " << t.rbf << " s";
        if (t.biharmonic > 0) out << ", biharmonic " << t.biharmonic << " s";
    } else {
        out << "baked rig:  loaded in " << 1e3 * rig.loadSeconds << " ms (" << printable(*rig.bakedWith) << ")";  // the file's text, escaped
    }
    return out.str();
}

}  // namespace fd::cli
