#pragma once
/// \file marker_frame.h
/// One frame of labelled markers as a tracker hands it over: what a live stream carries.

#include <cstdint>
#include <string>
#include <vector>

namespace fd {

/// One marker of a frame, in the capture's units; NaN coordinates for one the tracker lost.
struct LabelledMarker {
    std::string label;
    float x = 0, y = 0, z = 0;
};

/// One capture frame: its number (frames arrive in order; a gap in the numbers is frames
/// lost) and its markers, in any order; a marker not sent is missing.
struct MarkerFrame {
    int32_t number = 0;
    std::vector<LabelledMarker> markers;
};

}  // namespace fd
