#include "chapter02_basic/square/fill.h"

#include <cstdlib>

namespace cgfs {

std::string Name(const Fill& fill) {
    switch (fill.kind) {
    case FillKind::corner:
        return "corner";
    case FillKind::center:
        return "center";
    case FillKind::grid:
        return std::to_string(fill.n) + "x" + std::to_string(fill.n);
    case FillKind::predominant:
        return "predominant";
    case FillKind::average:
        return "average";
    }
    return "?";
}

std::optional<Fill> ParseFill(const std::string& text) {
    for (FillKind kind :
         {FillKind::corner, FillKind::center, FillKind::predominant, FillKind::average})
        if (text == Name(Fill{kind, 1}))
            return Fill{kind, 1};
    // NxN: the same N twice, 1..64, digits only and no leading zero.
    const std::size_t x = text.find('x');
    if (x == std::string::npos || x == 0 || x > 2 || text.substr(x + 1) != text.substr(0, x))
        return std::nullopt;
    const std::string side = text.substr(0, x);
    if (side[0] == '0' || side.find_first_not_of("0123456789") != std::string::npos)
        return std::nullopt;
    const int n = std::atoi(side.c_str());
    if (n < 1 || n > kMaxGridSide)
        return std::nullopt;
    return Fill{FillKind::grid, n};
}

} // namespace cgfs
