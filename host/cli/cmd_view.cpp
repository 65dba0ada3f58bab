// `facedrive view`: a self-contained web page that plays a .glb (the viewer's files and
// three.js embedded at build time, host/viewer/).
#include <unistd.h>

#include <cstdio>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <memory>

#include <facedrive/core/atomic_file.h>
#include <facedrive/core/file_reading.h>
#include <facedrive/core/quoted_text.h>
#include "commands.h"
#ifdef FACEDRIVE_HAVE_VIEWER
#include "viewer_assets.h"
#endif

namespace fd::cli {
namespace {

namespace fs = std::filesystem;

struct ViewArgs {
    std::string glb, out;
    bool quiet = false;
};

/// A glTF binary's header: magic "glTF", version 2, the file's length.
Result<void> checkGlb(const std::string& bytes, const std::string& name) {
    uint32_t header[3] = {0, 0, 0};
    if (bytes.size() >= sizeof header) std::memcpy(header, bytes.data(), sizeof header);
    if (bytes.size() < sizeof header || std::memcmp(bytes.data(), "glTF", 4) != 0)
        return makeError(ErrorCode::InvalidInput, name + ": not a glTF binary (.glb: no \"glTF\" magic at the start)");
    if (header[1] != 2) return makeError(ErrorCode::InvalidInput, name + ": glTF binary version " + std::to_string(header[1]) + ", the viewer reads version 2");
    if (header[2] != bytes.size())
        return makeError(ErrorCode::InvalidInput, name + ": the header says " + std::to_string(header[2]) + " bytes, the file has " + std::to_string(bytes.size()) +
                                                      " (truncated?)");
    return {};
}

int runView(const ViewArgs& args) {
#ifndef FACEDRIVE_HAVE_VIEWER
    (void)args;
    return reportError(makeError(ErrorCode::Unsupported, "this facedrive was built without the viewer's three.js: run scripts/install_deps.sh "
                                                         "(npm ci --prefix host/viewer), then configure and build again"));
#else
    auto glb = readWholeFile(args.glb, "a glTF binary");
    if (!glb) return reportError(glb.error());
    if (auto valid = checkGlb(*glb, args.glb); !valid) return reportError(valid.error());
    std::error_code ec;
    const fs::path out(args.out);
    if (fs::exists(out, ec) && !(fs::is_directory(out, ec) && fs::is_empty(out, ec)))
        return reportError(makeError(ErrorCode::InvalidInput, "--out " + quote(args.out) + ": exists and is not an empty folder"));
    // Written beside it, then renamed: the folder appears whole or not at all.
    const fs::path temporary = out.string() + ".tmp-" + std::to_string(::getpid());
    fs::remove_all(temporary, ec);
    auto write = [&](const std::string& path, std::string_view bytes) -> Result<void> {
        const fs::path target = temporary / path;
        fs::create_directories(target.parent_path(), ec);
        if (ec) return makeError(ErrorCode::IoError, target.parent_path().string() + ": cannot create the folder (" + ec.message() + ")");
        return writeFileAtomically(target.string(), bytes);
    };
    Result<void> written = write("face.glb", *glb);
    for (const viewer::Asset& asset : viewer::assets())
        if (written) written = write(asset.path, asset.bytes());
    if (written && fs::exists(out, ec)) fs::remove(out, ec);  // the empty folder it replaces
    if (written) {
        fs::rename(temporary, out, ec);
        if (ec) written = makeError(ErrorCode::IoError, args.out + ": cannot create (" + ec.message() + ")");
    }
    if (!written) {
        fs::remove_all(temporary, ec);
        return reportError(written.error());
    }
    if (!args.quiet)
        std::printf("facedrive view: wrote %s/index.html, face.glb and three.js %s\n"
                    "  browsers load modules only over HTTP: serve the folder (python3 -m http.server -d %s) and open http://localhost:8000/\n",
                    printable(args.out).c_str(), viewer::threeVersion(), printable(args.out).c_str());
    return 0;
#endif
}

}  // namespace

Command addViewCommand(CLI::App& parent) {
    auto a = std::make_shared<ViewArgs>();
    CLI::App* app = parent.add_subcommand("view", "Write a web page that plays a .glb (orbit, play, frame scrubber; three.js included, nothing fetched)");
    app->add_option("GLB", a->glb, "The glTF binary, e.g. from `animate --out FACE.glb` or `export`")->required();
    app->add_option("--out", a->out, "A new (or empty) folder for the page")->required();
    app->add_flag("--quiet", a->quiet, "Print nothing but errors");
    return {app, [a] { return runView(*a); }};
}

}  // namespace fd::cli
