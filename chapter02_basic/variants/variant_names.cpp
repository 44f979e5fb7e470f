#include "chapter02_basic/variants/variant.h"

#include <limits>

namespace cgfs {

std::string LongDoubleKind() {
    constexpr int digits = std::numeric_limits<long double>::digits;
    const std::string bits = std::to_string(digits) + "-bit significand";
    if (digits == std::numeric_limits<double>::digits)
        return "double itself, " + bits;
    if (digits == 64)
        return "x87, " + bits;
    if (digits == 113)
        return "IEEE quad, " + bits;
    return bits;
}

std::string Name(Precision precision) {
    switch (precision) {
    case Precision::float_:
        return "float";
    case Precision::double_:
        return "double";
    case Precision::long_double:
        return "long-double";
    case Precision::exact:
        return "exact";
    }
    return "?";
}

std::string Name(Quadratic quadratic) {
    return quadratic == Quadratic::book ? "book" : "stable";
}

std::string Name(const Variant& variant) {
    if (variant.precision == Precision::exact)
        return "exact";
    return Name(variant.precision) + "/" + Name(variant.quadratic);
}

std::optional<Precision> ParsePrecision(const std::string& text) {
    for (Precision p :
         {Precision::float_, Precision::double_, Precision::long_double, Precision::exact})
        if (text == Name(p))
            return p;
    return std::nullopt;
}

std::optional<Quadratic> ParseQuadratic(const std::string& text) {
    for (Quadratic q : {Quadratic::book, Quadratic::stable})
        if (text == Name(q))
            return q;
    return std::nullopt;
}

std::vector<Variant> VariantsFor(int long_double_digits) {
    std::vector<Variant> all = {
        {Precision::double_, Quadratic::book},
        {Precision::double_, Quadratic::stable},
        {Precision::float_, Quadratic::book},
        {Precision::float_, Quadratic::stable},
    };
    if (long_double_digits != std::numeric_limits<double>::digits)
        all.insert(all.end(), {{Precision::long_double, Quadratic::book},
                               {Precision::long_double, Quadratic::stable}});
    all.push_back({Precision::exact, Quadratic::book});
    return all;
}

const std::vector<Variant>& AllVariants() {
    static const std::vector<Variant> all = VariantsFor(std::numeric_limits<long double>::digits);
    return all;
}

} // namespace cgfs
