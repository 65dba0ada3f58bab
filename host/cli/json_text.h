#pragma once
/// \file json_text.h
/// A JSON string literal for the commands' --json output (paths and labels may hold quotes).

#include <string>

#include <facedrive/core/quoted_text.h>

namespace fd::cli {

/// `s` quoted, with quotes and backslashes escaped; control bytes and invalid UTF-8 are
/// written as \xNN text first (fd::printable).
inline std::string jsonString(const std::string& text) {
    const std::string s = printable(text);
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        if (static_cast<unsigned char>(c) >= 0x20) out += c;
    }
    return out + "\"";
}

}  // namespace fd::cli
