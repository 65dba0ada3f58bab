#pragma once
/// \file mocap_c3d.h
/// C3D motion-capture files (c3d.org): Intel, DEC (VAX floats) and MIPS (big-endian)
/// processor types; scaled-integer and float point data.

#include <string>

#include <facedrive/capture/marker_set.h>
#include <facedrive/core/result.h>

namespace fd {

/// Reads the 3D points of a C3D file. Parameters are walked by their offsets; the POINT
/// group's USED, SCALE, RATE, FRAMES and DATA_START override the header where present and
/// non-zero; labels come from POINT:LABELS, LABELS2, ... (blank labels become "Point<i>");
/// POINT:UNITS gives the units. A negative residual marks a sample missing. Point data
/// shorter than declared is read to the last whole frame with a warning; a truncated
/// header or parameter section, or no whole frame, is an error naming the file and the
/// place.
Result<MarkerSet> readC3d(const std::string& path);

/// Parses C3D bytes already in memory; `name` is used in messages.
Result<MarkerSet> parseC3d(const std::string& bytes, const std::string& name);

}  // namespace fd
