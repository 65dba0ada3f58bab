#pragma once
/// \file cleaning_options.h
/// --clean, --clean-spike and --clean-jump (facedrive/capture/marker_cleaning.h), and the
/// cleaning's findings as JSON, for every command that reads a capture.

#include <string>

#include <CLI/CLI.hpp>

#include <facedrive/capture/marker_cleaning.h>

namespace fd::cli {

struct CleaningArgs {
    std::string mode = "repair";
    double spikeMm = CleaningOptions{}.spikeMm;
    double jumpMm = CleaningOptions{}.jumpMm;
};

/// Registers --clean (unless `withMode` is false: the command only reports), --clean-spike
/// and --clean-jump.
void addCleaningOptions(CLI::App* app, CleaningArgs& args, bool withMode = true);
CleaningOptions cleaningOptions(const CleaningArgs& args);

/// `"cleaning":{...}`: the totals, each marker's findings (frame spans), swaps and
/// unresolved jumps, marker labels as JSON strings.
std::string cleaningJson(const CleaningReport& report);

}  // namespace fd::cli
