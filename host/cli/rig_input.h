#pragma once
/// \file rig_input.h
/// The rig of every command that runs one: `--rig` a rig file (JSON, its precompute runs
/// now) or a baked rig (.fdrig, loaded as it is), and `--mesh`.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <facedrive/io/rig_loading.h>
#include <facedrive/runtime/deformation_method.h>
#include "deformation_options.h"

namespace fd::cli {

/// Registers --rig (required unless `optional`) and --mesh.
void addRigInputOptions(CLI::App* app, std::string& rig, std::string& mesh, bool optional = false);

/// Loads --rig for `methods`: a rig file is built with the precompute options of `args`;
/// a baked rig refuses precompute options given on the command line and methods it was
/// baked without, and `mesh` (when given) must be the mesh it was baked for.
Result<LoadedRig> loadRigInput(const std::string& rig, const std::string& mesh, const DeformationArgs& args, const std::vector<DeformationMethod>& methods);

/// One line for the reports: the precompute's stages and times, or the bake and the load time.
std::string rigSourceText(const LoadedRig& rig);

}  // namespace fd::cli
