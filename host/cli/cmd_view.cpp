// `facedrive view`: a self-contained web page that plays a .glb (the viewer's files and
// three.js embedded at build time, host/viewer/).
#include <cstdint>
#include <cstdio>
#include <cstring>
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
        return makeError(ErrorCode::InvalidInput,
                         name + ": the header says " + std::to_string(header[2]) + " bytes, the file has " + std::to_string(bytes.size()) + " (truncated?)");
    return {};
}

int runView(const ViewArgs& args) {
#ifndef FACEDRIVE_HAVE_VIEWER
    (void)args;
    return reportError(makeError(ErrorCode::Unsupported,
                                 "this facedrive was built without the viewer's three.js: run scripts/install_deps.sh "
                                 "(npm ci --prefix host/viewer), then configure and build again"));
#else
    auto glb = readWholeFile(args.glb, "a glTF binary");
    if (!glb) return reportError(glb.error());
    if (auto valid = checkGlb(*glb, args.glb); !valid) return reportError(valid.error());
    auto folder = AtomicFolderWriter::open(args.out, "a web page");
    if (!folder) return reportError(folder.error());
    Result<void> written = folder->write("face.glb", *glb);
    for (const viewer::Asset& asset : viewer::assets())
        if (written) written = folder->write(asset.path, asset.bytes());
    if (written) written = folder->commit();
    if (!written) return reportError(written.error());
    if (!args.quiet)
        std::printf(
            "facedrive view: wrote %s/index.html, face.glb and three.js %s\n"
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
