#pragma once
// A scene number exactly as the reader wrote it: digits times a power of ten, no rounding.
// The listings take the doubles the parser rounds these to; the exact image takes these
// (docs/exact.md, "The scene as written").

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cgfs {

// (-1)^negative * significand * 10^exponent, the significand's digits without leading or
// trailing zeros: "" for 0, which is never negative and has exponent 0.
struct Decimal {
    bool negative = false;
    std::string significand;
    long exponent = 0;
    friend bool operator==(const Decimal&, const Decimal&) = default;
};

// The value of a number in the scene notation: an optional sign, digits with an optional
// fraction, an optional exponent ("-1.5", ".5", "3e-8", "+2E+3"); nothing for other text.
std::optional<Decimal> ParseDecimal(std::string_view text);

// Every number of a scene as written, in Scene's order.
struct SceneDecimals {
    Decimal Vw, Vh, d;
    std::vector<std::array<Decimal, 4>> spheres; // center x, y, z, then radius
};

} // namespace cgfs
