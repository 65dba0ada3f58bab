#pragma once
/// \file option_words.h
/// What the front ends call the library's options (Error::option names a field of its
/// structs): the words of the command line's flag, which Python's keyword arguments
/// share ("mocap-units": --mocap-units, mocap_units).
#include <string>

namespace fd::toolkit {

/// The words of `option` joined by '-', e.g. "captureUnits" -> "mocap-units"; empty for
/// an option no front end names.
std::string optionWords(const std::string& option);

}  // namespace fd::toolkit
