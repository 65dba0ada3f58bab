#include <facedrive/core/quoted_text.h>

#include <algorithm>
#include <cstdio>

namespace fd {
namespace {

/// Length of the valid UTF-8 sequence starting at text[i] (1 to 4), or 0 if invalid.
size_t utf8Length(std::string_view text, size_t i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    size_t length = 0;
    unsigned int code = 0;
    if (c < 0x80) return 1;
    if ((c & 0xE0) == 0xC0) length = 2, code = c & 0x1F;
    else if ((c & 0xF0) == 0xE0) length = 3, code = c & 0x0F;
    else if ((c & 0xF8) == 0xF0) length = 4, code = c & 0x07;
    else return 0;
    if (i + length > text.size()) return 0;
    for (size_t k = 1; k < length; ++k) {
        const unsigned char d = static_cast<unsigned char>(text[i + k]);
        if ((d & 0xC0) != 0x80) return 0;
        code = (code << 6) | (d & 0x3F);
    }
    const unsigned int smallest[] = {0, 0, 0x80, 0x800, 0x10000};
    if (code < smallest[length] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return 0;  // overlong, too big, surrogate
    if (code >= 0x80 && code < 0xA0) return 0;                                                       // C1 controls
    return length;
}

void appendEscaped(std::string& out, std::string_view text, size_t maxBytes, bool quoting) {
    for (size_t i = 0; i < text.size();) {
        if (out.size() >= maxBytes) {
            out += "...";
            return;
        }
        const unsigned char c = static_cast<unsigned char>(text[i]);
        const size_t length = utf8Length(text, i);
        if (length > 1) {
            out.append(text.substr(i, length));
            i += length;
            continue;
        }
        if (c == '\n') out += "\\n";
        else if (c == '\r') out += "\\r";
        else if (c == '\t') out += "\\t";
        else if (c < 0x20 || c == 0x7F || length == 0 || (quoting && (c == '\\' || c == '\''))) {
            char hex[8];
            std::snprintf(hex, sizeof hex, "\\x%02X", c);
            out += hex;
        } else {
            out += static_cast<char>(c);
        }
        ++i;
    }
}

}  // namespace

std::string quote(std::string_view text, size_t maxBytes) {
    std::string out = "'";
    appendEscaped(out, text, maxBytes == std::string::npos ? maxBytes : maxBytes + 1, true);
    return out + "'";
}

std::string printable(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (size_t start = 0; start <= text.size();) {  // keep the message's own line breaks
        const size_t end = std::min(text.find('\n', start), text.size());
        appendEscaped(out, text.substr(start, end - start), std::string::npos, false);
        if (end == text.size()) break;
        out += '\n';
        start = end + 1;
    }
    return out;
}

}  // namespace fd
