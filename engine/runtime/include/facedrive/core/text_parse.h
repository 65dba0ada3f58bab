#pragma once
/// \file text_parse.h
/// Strict, locale-independent parsing of numbers and tokens in text formats.

#include <string>
#include <string_view>
#include <vector>

namespace fd {

/// Parses the whole token as a finite or non-finite double; false on any junk.
bool parseDouble(std::string_view token, double& out);

/// Parses the whole token as a base-10 int; false on junk or overflow.
bool parseInt(std::string_view token, int& out);

/// Splits on runs of spaces and tabs.
std::vector<std::string_view> splitWhitespace(std::string_view line);

/// Splits on a single delimiter character, keeping empty fields.
std::vector<std::string_view> splitFields(std::string_view line, char delimiter);

/// Removes leading and trailing spaces, tabs, CR and LF.
std::string_view trim(std::string_view text);

/// "path:line" for error messages.
std::string placeOf(const std::string& file, int line);

}  // namespace fd
