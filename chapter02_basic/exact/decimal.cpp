#include "chapter02_basic/exact/decimal.h"

#include <cstddef>

namespace cgfs {

namespace {

bool IsDigit(char c) {
    return c >= '0' && c <= '9';
}

// Digits from text[i] on, appended to `digits`; returns how many.
std::size_t ReadDigits(std::string_view text, std::size_t& i, std::string& digits) {
    const std::size_t from = i;
    while (i < text.size() && IsDigit(text[i]))
        digits += text[i++];
    return i - from;
}

// An exponent's digits, saturated far beyond any exponent a finite double can need: a value
// a scene holds has a significand of at most a megabyte of digits.
constexpr long kExponentLimit = 1L << 40;
long ReadExponent(std::string_view text, std::size_t& i) {
    long value = 0;
    while (i < text.size() && IsDigit(text[i])) {
        if (value < kExponentLimit)
            value = value * 10 + (text[i] - '0');
        ++i;
    }
    return value;
}

} // namespace

std::optional<Decimal> ParseDecimal(std::string_view text) {
    Decimal decimal;
    std::size_t i = 0;
    if (i < text.size() && (text[i] == '+' || text[i] == '-'))
        decimal.negative = text[i++] == '-';
    std::string digits;
    std::size_t mantissa = ReadDigits(text, i, digits);
    long exponent = 0;
    if (i < text.size() && text[i] == '.') {
        ++i;
        const std::size_t fraction = ReadDigits(text, i, digits);
        mantissa += fraction;
        exponent -= static_cast<long>(fraction);
    }
    if (mantissa == 0)
        return std::nullopt;
    if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
        ++i;
        bool negative = false;
        if (i < text.size() && (text[i] == '+' || text[i] == '-'))
            negative = text[i++] == '-';
        if (i == text.size() || !IsDigit(text[i]))
            return std::nullopt;
        const long written = ReadExponent(text, i);
        exponent += negative ? -written : written;
    }
    if (i != text.size())
        return std::nullopt;
    // Leading zeros carry nothing; trailing ones move into the exponent.
    const std::size_t first = digits.find_first_not_of('0');
    if (first == std::string::npos)
        return Decimal{};
    const std::size_t last = digits.find_last_not_of('0');
    exponent += static_cast<long>(digits.size() - 1 - last);
    decimal.significand = digits.substr(first, last - first + 1);
    decimal.exponent = exponent;
    return decimal;
}

} // namespace cgfs
