#include "common/printable.h"

#include <array>
#include <cstdio>
#include <utility>

namespace cgfs {

std::size_t Utf8Length(std::string_view s, std::size_t i) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
    const unsigned char b0 = byte(i);
    if (b0 < 0x80)
        return 1;
    std::size_t n;
    unsigned char lo = 0x80, hi = 0xBF; // the allowed range of the second byte
    if (b0 >= 0xC2 && b0 <= 0xDF)
        n = 2;
    else if (b0 >= 0xE0 && b0 <= 0xEF) {
        n = 3;
        lo = b0 == 0xE0 ? 0xA0 : 0x80;
        hi = b0 == 0xED ? 0x9F : 0xBF;
    } else if (b0 >= 0xF0 && b0 <= 0xF4) {
        n = 4;
        lo = b0 == 0xF0 ? 0x90 : 0x80;
        hi = b0 == 0xF4 ? 0x8F : 0xBF;
    } else
        return 0;
    if (i + n > s.size() || byte(i + 1) < lo || byte(i + 1) > hi)
        return 0;
    for (std::size_t k = 2; k < n; ++k)
        if (byte(i + k) < 0x80 || byte(i + k) > 0xBF)
            return 0;
    return n;
}

char32_t Utf8CodePoint(std::string_view s, std::size_t i, std::size_t n) {
    static constexpr unsigned char kLeadMask[] = {0, 0x7F, 0x1F, 0x0F, 0x07};
    char32_t c = static_cast<unsigned char>(s[i]) & kLeadMask[n];
    for (std::size_t k = 1; k < n; ++k)
        c = (c << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
    return c;
}

std::string CodePointName(char32_t c) {
    char text[16];
    std::snprintf(text, sizeof text, "U+%04X", static_cast<unsigned>(c));
    return text;
}

std::string_view CharacterName(char32_t c) {
    static constexpr std::pair<char32_t, std::string_view> kNames[] = {
        {0x0085, "NEL, next line"},
        {0x009B, "C1 control, CSI"},
        {0x00A0, "no-break space"},
        {0x00AD, "soft hyphen"},
        {0x0391, "Greek capital letter alpha"},
        {0x0392, "Greek capital letter beta"},
        {0x0395, "Greek capital letter epsilon"},
        {0x0397, "Greek capital letter eta"},
        {0x0399, "Greek capital letter iota"},
        {0x039A, "Greek capital letter kappa"},
        {0x039C, "Greek capital letter mu"},
        {0x039D, "Greek capital letter nu"},
        {0x039F, "Greek capital letter omicron"},
        {0x03A1, "Greek capital letter rho"},
        {0x03A4, "Greek capital letter tau"},
        {0x03A5, "Greek capital letter upsilon"},
        {0x03A7, "Greek capital letter chi"},
        {0x03B1, "Greek small letter alpha"},
        {0x03B5, "Greek small letter epsilon"},
        {0x03B9, "Greek small letter iota"},
        {0x03BA, "Greek small letter kappa"},
        {0x03BD, "Greek small letter nu"},
        {0x03BF, "Greek small letter omicron"},
        {0x03C1, "Greek small letter rho"},
        {0x03C5, "Greek small letter upsilon"},
        {0x03C7, "Greek small letter chi"},
        {0x0405, "Cyrillic capital letter dze"},
        {0x0406, "Cyrillic capital letter byelorussian-ukrainian i"},
        {0x0408, "Cyrillic capital letter je"},
        {0x0410, "Cyrillic capital letter a"},
        {0x0412, "Cyrillic capital letter ve"},
        {0x0415, "Cyrillic capital letter ie"},
        {0x041A, "Cyrillic capital letter ka"},
        {0x041C, "Cyrillic capital letter em"},
        {0x041D, "Cyrillic capital letter en"},
        {0x041E, "Cyrillic capital letter o"},
        {0x0420, "Cyrillic capital letter er"},
        {0x0421, "Cyrillic capital letter es"},
        {0x0422, "Cyrillic capital letter te"},
        {0x0425, "Cyrillic capital letter ha"},
        {0x0430, "Cyrillic small letter a"},
        {0x0435, "Cyrillic small letter ie"},
        {0x043E, "Cyrillic small letter o"},
        {0x0440, "Cyrillic small letter er"},
        {0x0441, "Cyrillic small letter es"},
        {0x0443, "Cyrillic small letter u"},
        {0x0445, "Cyrillic small letter ha"},
        {0x0455, "Cyrillic small letter dze"},
        {0x0456, "Cyrillic small letter byelorussian-ukrainian i"},
        {0x0458, "Cyrillic small letter je"},
        {0x2000, "en quad"},
        {0x2001, "em quad"},
        {0x2002, "en space"},
        {0x2003, "em space"},
        {0x2007, "figure space"},
        {0x2008, "punctuation space"},
        {0x2009, "thin space"},
        {0x200A, "hair space"},
        {0x200B, "zero width space"},
        {0x200C, "zero width non-joiner"},
        {0x200D, "zero width joiner"},
        {0x200E, "left-to-right mark"},
        {0x200F, "right-to-left mark"},
        {0x2028, "line separator"},
        {0x2029, "paragraph separator"},
        {0x202A, "left-to-right embedding"},
        {0x202B, "right-to-left embedding"},
        {0x202C, "pop directional formatting"},
        {0x202D, "left-to-right override"},
        {0x202E, "right-to-left override"},
        {0x202F, "narrow no-break space"},
        {0x2060, "word joiner"},
        {0x2066, "left-to-right isolate"},
        {0x2067, "right-to-left isolate"},
        {0x2068, "first strong isolate"},
        {0x2069, "pop directional isolate"},
        {0x3000, "ideographic space"},
        {0xFEFF, "BOM, zero width no-break space"},
    };
    for (const auto& [code, name] : kNames)
        if (code == c)
            return name;
    if (c >= 0x80 && c <= 0x9F)
        return "C1 control";
    if (c < 0x20 || c == 0x7F)
        return "control character";
    return "";
}

bool IsUnsafeToPrint(char32_t c) {
    return c < 0x20 || (c >= 0x7F && c <= 0x9F) || (c >= 0x200E && c <= 0x200F) ||
           (c >= 0x2028 && c <= 0x202E) || (c >= 0x2066 && c <= 0x2069);
}

std::string PrintableName(std::string_view name) {
    static const char kHex[] = "0123456789abcdef";
    std::string out;
    for (std::size_t i = 0; i < name.size();) {
        const std::size_t n = Utf8Length(name, i);
        const unsigned char b = static_cast<unsigned char>(name[i]);
        if (n == 0 || (n == 1 && IsUnsafeToPrint(b))) {
            if (b == '\n')
                out += "\\n";
            else if (b == '\t')
                out += "\\t";
            else if (b == '\r')
                out += "\\r";
            else
                out += std::string("\\x") + kHex[b >> 4] + kHex[b & 15];
            ++i;
            continue;
        }
        if (n > 1 && IsUnsafeToPrint(Utf8CodePoint(name, i, n))) {
            for (std::size_t k = 0; k < n; ++k) {
                const unsigned char e = static_cast<unsigned char>(name[i + k]);
                out += std::string("\\x") + kHex[e >> 4] + kHex[e & 15];
            }
        } else
            out.append(name.substr(i, n));
        i += n;
    }
    return out;
}

} // namespace cgfs
