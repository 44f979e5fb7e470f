#include "common/wrap.h"

namespace cgfs {

namespace {

// A UTF-8 continuation byte: not the start of a character.
bool Continues(char c) {
    return (static_cast<unsigned char>(c) & 0xC0) == 0x80;
}

// The start of the character after the one at `i`, at most `end`.
std::size_t NextCharacter(const std::string& text, std::size_t i, std::size_t end) {
    ++i;
    while (i < end && Continues(text[i]))
        ++i;
    return i;
}

// The start of the character before `i`, at least `begin`.
std::size_t PreviousCharacter(const std::string& text, std::size_t begin, std::size_t i) {
    while (i > begin) {
        --i;
        if (!Continues(text[i]))
            break;
    }
    return i;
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
        if (chars <= columns) {
            line.append(text, at, end - at);
            line_chars += chars;
        } else {
            // A word longer than a line: its first and last characters around "...", a line
            // in all (the end, where a path's file name and a place's line:column are, gets
            // the larger half).
            if (line_chars > 0 && flush())
                return lines;
            const std::size_t kept = columns > 3 ? columns - 3 : columns, head = kept / 2;
            std::size_t cut = at;
            for (std::size_t n = 0; n < head; ++n)
                cut = NextCharacter(text, cut, end);
            std::size_t tail = end;
            for (std::size_t n = 0; n < kept - head; ++n)
                tail = PreviousCharacter(text, at, tail);
            line.append(text, at, cut - at);
            if (columns > 3)
                line += "...";
            line.append(text, tail, end - tail);
            line_chars = columns;
        }
        at = end + 1;
    }
    if (!line.empty())
        lines.push_back(line);
    return lines;
}

} // namespace cgfs
