#pragma once
/// \file units.h
/// The length units facedrive reads and writes: "mm", "cm", "m".

#include <optional>
#include <string>

namespace fd {

/// Metres per unit for "mm", "cm", "m"; nullopt for anything else.
std::optional<double> metresPerUnit(const std::string& units);

}  // namespace fd
