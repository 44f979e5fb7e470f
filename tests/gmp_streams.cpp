// Built under libc++ only: GMP's three stream operators, which doctest calls to print the
// values of a failed check. Debian's libgmpxx defines them for libstdc++'s std::ostream, so a
// libc++ build cannot link them. Decimal; a float's digits follow the stream's precision.

#include <gmp.h>

#include <cstddef>
#include <ostream>

namespace {

// Writes a string GMP allocated, then frees it with GMP's own allocator.
std::ostream& Put(std::ostream& out, char* text) {
    out << text;
    void (*free_function)(void*, std::size_t) = nullptr;
    mp_get_memory_functions(nullptr, nullptr, &free_function);
    free_function(text, std::char_traits<char>::length(text) + 1);
    return out;
}

} // namespace

std::ostream& operator<<(std::ostream& out, mpz_srcptr z) {
    return Put(out, mpz_get_str(nullptr, 10, z));
}

std::ostream& operator<<(std::ostream& out, mpq_srcptr q) {
    return Put(out, mpq_get_str(nullptr, 10, q));
}

std::ostream& operator<<(std::ostream& out, mpf_srcptr f) {
    char* text = nullptr;
    gmp_asprintf(&text, "%.*Fg", static_cast<int>(out.precision()), f);
    return Put(out, text);
}
