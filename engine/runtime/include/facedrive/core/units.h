#pragma once
/// \file units.h
/// The length units facedrive reads and writes: "mm", "cm", "m".

#include <optional>
#include <string>

namespace fd {

/// Metres per unit for "mm", "cm", "m"; nullopt for anything else.
std::optional<double> metresPerUnit(const std::string& units);

/// The unit ("mm", "cm" or "m") in which `diagonal` (of a face's or head's bounding box,
/// or its markers') is a human one: 6 to 90 cm, the one nearest 25 cm where two are;
/// nullopt where none is (a head modelled at another scale: the units cannot be told).
std::optional<std::string> inferFaceUnits(double diagonal);

}  // namespace fd
