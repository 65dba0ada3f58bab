#pragma once
/// \file gltf_options.h
/// The glTF export options that `animate` and `export` share, and their report line.

#include <string>

#include <CLI/CLI.hpp>

#include <facedrive/io/gltf_export.h>

namespace fd::cli {

/// --targets K, --max-targets N, --no-normal-targets (the rate and units are the command's).
void addGltfOptions(CLI::App* app, GltfExportOptions& options);

/// "glTF, 12 components as 24 morph targets, 0.41% of the motion unexplained", where the
/// default target was not reached, that the --max-targets cap stopped it, and how far the
/// file's normals stray.
std::string gltfSummary(const GltfExportReport& report, const GltfExportOptions& options);

}  // namespace fd::cli
