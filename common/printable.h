#pragma once
// Text from outside (file names, scene text) made safe to print in a one-line
// message: nothing reaches the terminal raw but printable text.

#include <cstddef>
#include <string>
#include <string_view>

namespace cgfs {

// The length of the UTF-8 sequence at s[i], or 0 when it is not valid UTF-8
// (overlong forms, surrogates and code points above U+10FFFF included).
std::size_t Utf8Length(std::string_view s, std::size_t i);

// The code point of the valid UTF-8 sequence of length n at s[i].
char32_t Utf8CodePoint(std::string_view s, std::size_t i, std::size_t n);

// "U+00A0", four hex digits at least.
std::string CodePointName(char32_t c);

// The name of an invisible, confusable or control character, or "" (a small table:
// no-break and other spaces, BOM, NEL, U+2028/2029, bidi and C1 controls, and the
// Cyrillic and Greek look-alikes of Latin letters).
std::string_view CharacterName(char32_t c);

// Does printing c raw risk a message a person cannot read? C0 and C1 controls,
// DEL, bidi controls, line and paragraph separators.
bool IsUnsafeToPrint(char32_t c);

// A file name as messages write it: as it is, unless it holds a control
// character, a newline or invalid UTF-8, which are escaped (\n, \t, \x1b, \xff).
std::string PrintableName(std::string_view name);

} // namespace cgfs
