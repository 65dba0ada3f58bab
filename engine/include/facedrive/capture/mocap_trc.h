#pragma once
/// \file mocap_trc.h
/// TRC marker files (Motion Analysis, OpenSim): tab-separated, a three-line header with
/// DataRate, NumFrames, NumMarkers and Units, a marker-name row and an X1 Y1 Z1 row,
/// then Frame# Time x y z ... rows; empty fields are missing samples.

#include <string>

#include <facedrive/capture/marker_set.h>
#include <facedrive/core/result.h>

namespace fd {

/// Reads a TRC file; errors name file, line and problem.
Result<MarkerSet> readTrc(const std::string& path);

/// Parses TRC text; `name` is used in messages.
Result<MarkerSet> parseTrc(const std::string& text, const std::string& name);

/// TRC text of a marker set (units "mm" when the set does not say; rate 1 when unknown).
std::string formatTrc(const MarkerSet& markers, const std::string& fileName);

}  // namespace fd
