#pragma once
// Colors are (R, G, B), each an integer 0..255 (Chapter 1).

#include <cstdint>

namespace cgfs {

struct Color {
    std::uint8_t r = 0, g = 0, b = 0;
    friend bool operator==(const Color&, const Color&) = default;
};

} // namespace cgfs
