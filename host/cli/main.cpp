// facedrive: animate a face mesh from sparse motion-capture markers.
#include <iostream>
#include <vector>

#include <facedrive/core/quoted_text.h>
#include <facedrive/toolkit/allocator_tuning.h>
#include <facedrive/toolkit/option_words.h>
#include <facedrive/version.h>
#include "commands.h"

namespace fd::cli {

std::string flagOf(const std::string& option) {
    const std::string words = toolkit::optionWords(option);
    return words.empty() ? "" : "--" + words;
}

namespace {
std::string withFlag(const std::string& message, const std::string& option) {
    const std::string flag = flagOf(option);
    return flag.empty() ? message : flag + ": " + message;
}
}  // namespace

int reportError(const Error& error) {
    std::cerr << "facedrive: error: " << printable(withFlag(error.message, error.option)) << '\n';
    return 1;
}

void reportWarning(const std::string& message, const std::string& option) {
    std::cerr << "facedrive: warning: " << printable(withFlag(message, option)) << '\n';
}

}  // namespace fd::cli

int main(int argc, char** argv) {
    fd::toolkit::tuneAllocatorForLargeArrays();
    CLI::App app{
        "facedrive: drives a 3D face mesh from sparse facial motion-capture markers "
        "(Li, Zhang, Zhou, Wei 2013, hybrid PBW + multiquadric RBF)."};
    app.set_version_flag("--version", "facedrive " FACEDRIVE_VERSION_STRING);
    app.require_subcommand(1);
    std::vector<fd::cli::Command> commands = {
        fd::cli::addDemoCommand(app),      fd::cli::addAnimateCommand(app), fd::cli::addBakeCommand(app),     fd::cli::addEvalCommand(app),
        fd::cli::addExportCommand(app),    fd::cli::addRenderCommand(app),  fd::cli::addViewCommand(app),     fd::cli::addRigCommand(app),
        fd::cli::addConvertCommand(app),   fd::cli::addStreamCommand(app),  fd::cli::addLiveCommand(app),     fd::cli::addBenchCommand(app),
        fd::cli::addGeodesicsCommand(app), fd::cli::addInfoCommand(app),    fd::cli::addTransferCommand(app), fd::cli::addTrackCommand(app),
        fd::cli::addBatchCommand(app),
    };
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    for (const auto& command : commands)
        if (command.app->parsed()) return command.run();
    return 2;
}
