#pragma once
/// \file mocap_reader.h
/// Any supported capture file, chosen by its extension (.c3d, .trc, .csv).

#include <string>

#include <facedrive/capture/marker_set.h>
#include <facedrive/core/result.h>

namespace fd {

/// Reads a C3D, TRC or CSV capture by extension (case-insensitive); an unknown extension
/// is an error naming the supported ones.
Result<MarkerSet> readMocap(const std::string& path);

/// Writes a capture as CSV or TRC (by the extension of `path`), atomically.
Result<void> writeMocap(const MarkerSet& markers, const std::string& path);

}  // namespace fd
