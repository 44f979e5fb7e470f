#include "common/wrap.h"

namespace cgfs {

namespace {

// A UTF-8 continuation byte: not the start of a character.
bool Continues(char c) {
    return (static_cast<unsigned char>(c) & 0xC0) == 0x80;
}

} // namespace

std::vector<std::string> WrapText(const std::string& text, std::size_t columns,
                                  std::size_t max_lines) {
    std::vector<std::string> lines;
    if (columns == 0 || max_lines == 0)
        return lines;
    std::string line;
    std::size_t line_chars = 0;
    const auto flush = [&] {
        lines.push_back(line);
        line.clear();
        line_chars = 0;
        return lines.size() == max_lines;
    };
    std::size_t at = 0;
    while (at < text.size()) {
        // The next word and its length in characters.
        std::size_t end = at, chars = 0;
        while (end < text.size() && text[end] != ' ') {
            chars += !Continues(text[end]);
            ++end;
        }
        if (line_chars > 0 && line_chars + 1 + chars > columns && flush())
            return lines;
        if (line_chars > 0) {
            line += ' ';
            ++line_chars;
        }
        // A word longer than a line goes on in pieces of a whole line each.
        for (std::size_t i = at; i < end;) {
            std::size_t next = i + 1;
            while (next < end && Continues(text[next]))
                ++next;
            if (line_chars == columns && flush())
                return lines;
            line.append(text, i, next - i);
            ++line_chars;
            i = next;
        }
        at = end + 1;
    }
    if (!line.empty())
        lines.push_back(line);
    return lines;
}

} // namespace cgfs
