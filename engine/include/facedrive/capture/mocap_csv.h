#pragma once
/// \file mocap_csv.h
/// Marker trajectories as CSV (docs/CLI.md, file formats): a header row, columns <label>_X,<label>_Y,
/// <label>_Z, optional `frame` and `time_s` (or `time`) columns, `#` comment lines;
/// an empty or NaN field is a missing sample. CSV carries no units.

#include <string>

#include <facedrive/capture/marker_set.h>
#include <facedrive/core/result.h>

namespace fd {

/// Reads a CSV capture; errors name file, line, column and problem (text or infinite
/// values, wrong field counts, incomplete or duplicate labels, no frames).
Result<MarkerSet> readMocapCsv(const std::string& path);

/// Parses CSV text; `name` is used in error messages.
Result<MarkerSet> parseMocapCsv(const std::string& text, const std::string& name);

/// CSV text of a marker set in the same layout (missing samples as empty fields).
std::string formatMocapCsv(const MarkerSet& markers);

}  // namespace fd
