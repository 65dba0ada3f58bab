// `facedrive batch`: every take under a folder animated with one baked rig on Dask. The
// scheduling is Dask's, in Python (facedrive._batch); this command hands its arguments to
// that module with the Python the package was built for, and each take runs this binary's
// own `animate`.
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"

namespace fd::cli {
namespace {

struct BatchArgs {
    std::string takes, rig, out, format = "pc2", scheduler;
    int workers = 0, threads = 0;
    bool weights = false, quiet = false;
    std::vector<std::string> animateArgs;  // after --
};

#if defined(FACEDRIVE_PYTHON_EXECUTABLE)
/// This binary's path: each take runs its own `animate`.
std::filesystem::path selfPath() {
    std::error_code ec;
    auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
    return ec ? std::filesystem::path() : self;
}

/// The folder holding the facedrive package: the build tree's (beside this binary) or the
/// installed one (FACEDRIVE_PYTHON_INSTALL_DIR under the prefix above bin/).
std::string packageParent(const std::filesystem::path& self) {
    const auto dir = self.parent_path();
    for (const auto& candidate : {dir / "python", dir.parent_path() / FACEDRIVE_PYTHON_INSTALL_DIR})
        if (std::filesystem::exists(candidate / "facedrive" / "_batch.py")) return candidate.string();
    return "";
}

int runBatch(const BatchArgs& a) {
    const auto self = selfPath();
    const std::string package = packageParent(self);
    if (package.empty())
        return reportError(makeError(ErrorCode::InvalidInput, "batch needs facedrive's Python package beside this binary (build/python, or installed under " +
                                                                  std::string(FACEDRIVE_PYTHON_INSTALL_DIR) + ")"));
    const char* old = std::getenv("PYTHONPATH");
    const std::string path = package + (old && *old ? ":" + std::string(old) : "");
    ::setenv("PYTHONPATH", path.c_str(), 1);
    std::vector<std::string> args = {FACEDRIVE_PYTHON_EXECUTABLE,
                                     "-c",
                                     "import sys, facedrive._batch as b; sys.exit(b.main())",
                                     a.takes,
                                     "--rig",
                                     a.rig,
                                     "--out",
                                     a.out,
                                     "--format",
                                     a.format,
                                     "--facedrive",
                                     self.string()};
    if (a.weights) args.push_back("--weights");
    if (a.quiet) args.push_back("--quiet");
    if (a.workers > 0) args.insert(args.end(), {"--workers", std::to_string(a.workers)});
    if (a.threads > 0) args.insert(args.end(), {"--threads", std::to_string(a.threads)});
    if (!a.scheduler.empty()) args.insert(args.end(), {"--scheduler", a.scheduler});
    args.push_back("--");
    args.insert(args.end(), a.animateArgs.begin(), a.animateArgs.end());
    std::vector<char*> argv;
    for (auto& s : args) argv.push_back(s.data());
    argv.push_back(nullptr);
    ::execv(FACEDRIVE_PYTHON_EXECUTABLE, argv.data());
    return reportError(makeError(ErrorCode::IoError, std::string("batch cannot start ") + FACEDRIVE_PYTHON_EXECUTABLE + ": " + std::strerror(errno)));
}
#else
int runBatch(const BatchArgs&) {
    return reportError(
        makeError(ErrorCode::InvalidInput, "batch runs on Dask through facedrive's Python module, which this build left out (pybind11 not found)"));
}
#endif

}  // namespace

Command addBatchCommand(CLI::App& parent) {
    auto a = std::make_shared<BatchArgs>();
    CLI::App* app = parent.add_subcommand(
        "batch",
        "Animate every capture under a folder with one baked rig on Dask (this machine's cores, or a cluster): atomic outputs, a manifest that "
        "skips complete takes when run again; animate's options after --");
    app->add_option("takes", a->takes, "A folder of captures (searched recursively: .c3d .trc .csv, videos, folders of frames), or one capture")->required();
    app->add_option("--rig", a->rig, "The baked rig (.fdrig, facedrive bake) every take is animated with")->required();
    app->add_option("--out", a->out, "The output folder: per take its animation, report and weights, and the batch's manifest")->required();
    app->add_option("--format", a->format, "Each take's animation: pc2, mdd, glb, or obj (a folder of frames)")
        ->check(CLI::IsMember({"pc2", "mdd", "glb", "obj"}))
        ->capture_default_str();
    app->add_flag("--weights", a->weights, "Also each take's blendshape weights (TAKE.weights.csv; a blendshape method)");
    app->add_option("--workers", a->workers, "Worker processes of the LocalCluster on this machine (default: one per core)")->check(CLI::PositiveNumber);
    app->add_option("--threads", a->threads, "Evaluator threads per take (default: a host's cores shared among the takes it runs at once)")
        ->check(CLI::PositiveNumber);
    app->add_option("--scheduler", a->scheduler, "An existing Dask cluster's scheduler (tcp://HOST:PORT) instead of a LocalCluster");
    app->add_flag("--quiet", a->quiet, "No progress bar and no per-take errors on stderr (the JSON summary still has them)");
    app->add_option("animate", a->animateArgs, "animate's options for every take, after --");
    return {app, [a] { return runBatch(*a); }};
}

}  // namespace fd::cli
