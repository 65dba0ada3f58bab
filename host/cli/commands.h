#pragma once
/// \file commands.h
/// The subcommands of the `facedrive` command line, one file each.

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

#include <facedrive/core/result.h>

namespace fd::cli {

/// A registered subcommand and what to run when it was chosen; run returns the exit code.
struct Command {
    CLI::App* app = nullptr;
    std::function<int()> run;
};

Command addAnimateCommand(CLI::App& parent);
Command addBakeCommand(CLI::App& parent);
Command addBatchCommand(CLI::App& parent);
Command addBenchCommand(CLI::App& parent);
Command addConvertCommand(CLI::App& parent);
Command addDemoCommand(CLI::App& parent);
Command addRigCommand(CLI::App& parent);
Command addEvalCommand(CLI::App& parent);
Command addExportCommand(CLI::App& parent);
Command addGeodesicsCommand(CLI::App& parent);
Command addInfoCommand(CLI::App& parent);
Command addLiveCommand(CLI::App& parent);
Command addStreamCommand(CLI::App& parent);
Command addRenderCommand(CLI::App& parent);
Command addViewCommand(CLI::App& parent);
Command addTransferCommand(CLI::App& parent);
Command addTrackCommand(CLI::App& parent);

/// The flag that sets the library option `option` (Error::option, "neutralFrame" ->
/// "--neutral-frame"); empty for one the command line does not set.
std::string flagOf(const std::string& option);

/// Prints "facedrive: error: <message>" to stderr, "--flag: <message>" where the error is
/// about an option's value, and returns exit code 1. Like every message below, the text is
/// made printable first (fd::printable): input quoted in it cannot reach the terminal raw.
int reportError(const Error& error);

/// Prints "facedrive: warning: <message>" to stderr ("--flag: <message>" as reportError).
void reportWarning(const std::string& message, const std::string& option = "");

}  // namespace fd::cli
