#pragma once
// Text broken into lines of a monospace strip, in time linear in the text.

#include <cstddef>
#include <string>
#include <vector>

namespace cgfs {

// At most `max_lines` lines of at most `columns` characters (UTF-8 code points), broken at
// spaces only. A word longer than a whole line (a long path, a long number) is shortened in
// its middle to a line, its two ends kept around "...", so that no line splits a word.
// Stops reading the text once `max_lines` are full.
std::vector<std::string> WrapText(const std::string& text, std::size_t columns,
                                  std::size_t max_lines);

} // namespace cgfs
