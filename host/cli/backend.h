#pragma once
/// \file backend.h
/// --backend cpu|vulkan, the evaluator a command runs on (facedrive/standalone/evaluator_backend.h).

#include <string>

#include <CLI/CLI.hpp>

#include <facedrive/standalone/evaluator_backend.h>

namespace fd::cli {

/// Registers --backend cpu|vulkan on `app`.
void addBackendOption(CLI::App* app, std::string& backend);

}  // namespace fd::cli
