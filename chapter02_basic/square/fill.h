#pragma once
// How a pixel's square is filled (docs/square.md): the book's one ray through its corner, one
// ray through its center, N x N rays on a regular grid, or the certified predominant or
// average color of what is seen through the square.

#include <optional>
#include <string>

namespace cgfs {

enum class FillKind { corner, center, grid, predominant, average };

struct Fill {
    FillKind kind = FillKind::corner;
    int n = 1; // grid: N x N rays
    friend bool operator==(const Fill&, const Fill&) = default;
};

inline constexpr int kMaxGridSide = 64;

// "corner", "center", "4x4", "predominant", "average".
std::string Name(const Fill& fill);
// The names above, N from 1 to kMaxGridSide; nothing for anything else.
std::optional<Fill> ParseFill(const std::string& text);

// The certified fills decide by interval arithmetic on the scene as written, whatever the
// variant's arithmetic (certified_square.h).
inline bool IsCertified(const Fill& fill) {
    return fill.kind == FillKind::predominant || fill.kind == FillKind::average;
}

} // namespace cgfs
