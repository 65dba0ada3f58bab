#pragma once
/// \file gltf_options.h
/// The glTF export options that `animate` and `export` share, and their report line.

#include <string>

#include <CLI/CLI.hpp>

#include <facedrive/io/gltf_export.h>

namespace fd::cli {

/// --targets K, --max-targets N.
void addMorphTargetOptions(CLI::App* app, MorphTargetOptions& options);

/// "glTF, 12 components as 24 morph targets, 0.41% of the motion unexplained", and where
/// the default target was not reached, that the --max-targets cap stopped it.
std::string gltfSummary(const GltfExportReport& report, const MorphTargetOptions& options);

}  // namespace fd::cli
