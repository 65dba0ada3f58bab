// Untrusted text quoted in messages reaches a terminal printable.
#include <facedrive/core/quoted_text.h>

#include <gtest/gtest.h>

namespace fd {
namespace {

/// True when `s` is valid UTF-8 with no control byte but newline.
bool isPrintable(const std::string& s) {
    for (size_t i = 0; i < s.size();) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        if (c < 0x80) {
            if ((c < 0x20 && c != '\n') || c == 0x7F) return false;
            ++i;
            continue;
        }
        const size_t length = (c & 0xE0) == 0xC0 ? 2 : (c & 0xF0) == 0xE0 ? 3 : (c & 0xF8) == 0xF0 ? 4 : 0;
        if (length == 0 || i + length > s.size()) return false;
        for (size_t k = 1; k < length; ++k)
            if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return false;
        i += length;
    }
    return true;
}

TEST(QuotedText, PlainTextIsQuotedAsItIs) {
    EXPECT_EQ(quote("ForeHead_M"), "'ForeHead_M'");
    EXPECT_EQ(quote("Wange links ä 顔"), "'Wange links ä 顔'");  // valid UTF-8 stays
}

TEST(QuotedText, ControlBytesQuotesAndInvalidUtf8AreEscaped) {
    EXPECT_EQ(quote("a\x1b[2Jb"), "'a\\x1B[2Jb'");
    EXPECT_EQ(quote("tab\there\nline"), "'tab\\there\\nline'");
    EXPECT_EQ(quote("it's"), "'it\\x27s'");
    EXPECT_EQ(quote("\xff\xfe"), "'\\xFF\\xFE'");
    EXPECT_EQ(quote("\xc0\xaf"), "'\\xC0\\xAF'");           // overlong encoding of '/'
    EXPECT_EQ(quote("\xed\xa0\x80"), "'\\xED\\xA0\\x80'");  // a UTF-16 surrogate
    EXPECT_EQ(quote("\xc2\x9b"), "'\\xC2\\x9B'");           // C1 control (CSI)
    EXPECT_EQ(quote("\xe4\xb8"), "'\\xE4\\xB8'");           // cut short
}

TEST(QuotedText, LongTextIsCutAtACharacterBoundary) {
    const std::string q = quote(std::string(500, 'x'), 40);
    EXPECT_EQ(q, "'" + std::string(40, 'x') + "...'");
    const std::string wide = quote(std::string(30, '\x7f'), 20);  // escapes count as written
    EXPECT_LE(wide.size(), 20u + 8u);
    EXPECT_TRUE(isPrintable(wide));
}

TEST(QuotedText, PrintableKeepsLineBreaksAndEscapesTheRest) {
    std::string binary;
    for (int c = 0; c < 256; ++c) binary += static_cast<char>(c);
    const std::string out = printable("header: " + binary + "\nnext line");
    EXPECT_TRUE(isPrintable(out));
    EXPECT_NE(out.find("\\x1B"), std::string::npos);
    EXPECT_NE(out.find("\nnext line"), std::string::npos);
}

}  // namespace
}  // namespace fd
