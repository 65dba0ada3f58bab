#pragma once
/// \file quoted_text.h
/// Quoting untrusted text (a CSV header, a label, a path) in messages: what reaches a
/// terminal is printable, so no escape sequence or invalid UTF-8 from a file gets through.

#include <string>
#include <string_view>

namespace fd {

/// `text` in single quotes, with control bytes, DEL, backslash, quotes and every byte of
/// invalid UTF-8 written as \xNN (\n, \r, \t as themselves escaped), valid UTF-8 kept;
/// longer than `maxBytes`: cut at a character boundary and ended with "...".
std::string quote(std::string_view text, size_t maxBytes = 120);

/// The same escaping without quotes or cutting, for whole messages.
std::string printable(std::string_view text);

}  // namespace fd
