#pragma once
/// \file json_text.h
/// A JSON string literal for the commands' --json output (paths and labels may hold quotes).

#include <string>

namespace fd::cli {

/// `s` quoted, with quotes and backslashes escaped and control characters dropped.
inline std::string jsonString(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        if (static_cast<unsigned char>(c) >= 0x20) out += c;
    }
    return out + "\"";
}

}  // namespace fd::cli
