// A hand-written recursive-descent parser for the notation of Figure 2-10
// (docs/scenes.md). The grammar nests only sphere blocks one level deep, so
// the call depth is fixed whatever the input.

#include "chapter02_basic/program/scene_file.h"

#include "common/printable.h"
#include "common/system/file_read.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <vector>

namespace cgfs {

namespace {

struct Position {
    int line, col;
};

std::string At(Position p) {
    return std::to_string(p.line) + ":" + std::to_string(p.col);
}

bool IsDigit(char c) {
    return c >= '0' && c <= '9';
}
bool IsLetter(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool IsWordChar(char c) {
    return IsLetter(c) || IsDigit(c);
}
// The characters of anything number-like or word-like, for quoting it whole.
bool IsRunChar(char c) {
    return IsWordChar(c) || c == '.' || c == '+' || c == '-';
}

// Quotes text for a message, cut short so a huge token cannot flood stderr;
// anything but printable ASCII is written as an escape (\u0435, \x01).
std::string Quote(std::string_view text) {
    constexpr std::size_t kMax = 40;
    static const char kHex[] = "0123456789abcdef";
    std::string out = "'";
    for (std::size_t i = 0; i < text.size() && i < kMax;) {
        const auto b = static_cast<unsigned char>(text[i]);
        const std::size_t n = Utf8Length(text, i);
        if (b >= 0x20 && b < 0x7F) {
            out += text[i];
        } else if (n > 1) {
            char escape[16];
            const auto c = static_cast<unsigned>(Utf8CodePoint(text, i, n));
            std::snprintf(escape, sizeof escape, c > 0xFFFF ? "\\U%08x" : "\\u%04x", c);
            out += escape;
        } else {
            out += std::string("\\x") + kHex[b >> 4] + kHex[b & 15];
        }
        i += n == 0 ? 1 : n;
    }
    if (text.size() > kMax)
        out += "...";
    return out + "'";
}

// A non-ASCII character that may be a letter, so part of a misspelt word; spaces,
// invisible marks and controls are not.
bool IsForeignLetter(char32_t c) {
    return c >= 0xC0 && !(c >= 0x2000 && c <= 0x206F) && c != 0xFEFF && c != 0x3000;
}

// A character that has no business where only ASCII is valid: "U+00A0 (no-break space)".
std::string Describe(char32_t c) {
    const std::string_view name = CharacterName(c);
    return CodePointName(c) + (name.empty() ? "" : " (" + std::string(name) + ")");
}

// Levenshtein distance, to name the nearest valid key for a misspelt one.
std::size_t Distance(std::string_view a, std::string_view b) {
    auto lower = [](char c) { return (c >= 'A' && c <= 'Z') ? char(c - 'A' + 'a') : c; };
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j)
        row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t above = row[j];
            const std::size_t substitute = diagonal + (lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1);
            row[j] = std::min({above + 1, row[j - 1] + 1, substitute});
            diagonal = above;
        }
    }
    return row[b.size()];
}

template <std::size_t N>
std::string DidYouMean(std::string_view word, const std::array<std::string_view, N>& valid) {
    if (word.size() > 40)
        return "";
    std::string_view best;
    std::size_t best_distance = std::string_view::npos;
    for (std::string_view v : valid)
        if (const std::size_t d = Distance(word, v); d < best_distance) {
            best = v;
            best_distance = d;
        }
    if (best_distance > std::max<std::size_t>(1, best.size() / 2))
        return "";
    return "; did you mean '" + std::string(best) + "'?";
}

constexpr std::array<std::string_view, 4> kKeys = {"viewport_size", "projection_plane_d",
                                                   "background_color", "sphere"};
constexpr std::array<std::string_view, 3> kFields = {"center", "radius", "color"};

template <std::size_t N>
int IndexOf(std::string_view word, const std::array<std::string_view, N>& names) {
    for (std::size_t i = 0; i < N; ++i)
        if (names[i] == word)
            return static_cast<int>(i);
    return -1;
}

struct Number {
    double value;
    Position position;
    std::string_view text;
};

ScenePlace Place(const Number& n) {
    return {n.position.line, n.position.col, std::string(n.text)};
}

class Parser {
  public:
    Parser(std::string_view text, const std::string& filename, ScenePlaces* places)
        : t_(text), filename_(filename), places_(places) {}

    Scene Parse();

  private:
    std::string_view t_;
    const std::string& filename_;
    ScenePlaces* places_;
    std::size_t i_ = 0, line_start_ = 0;
    int line_ = 1;

    Position Here() const { return {line_, static_cast<int>(i_ - line_start_) + 1}; }
    bool AtEnd() const { return i_ >= t_.size(); }
    char Peek() const { return AtEnd() ? '\0' : t_[i_]; }

    [[noreturn]] void Fail(Position p, const std::string& what) const {
        throw SceneError(filename_ + ":" + At(p) + ": error: " + what);
    }

    // Whitespace and # comments up to the end of the line, where LF, CRLF and a
    // lone CR (old Mac text) each end one line.
    void SkipSpace() {
        while (!AtEnd()) {
            const char c = t_[i_];
            if (c == '\n' || c == '\r') {
                i_ += (c == '\r' && i_ + 1 < t_.size() && t_[i_ + 1] == '\n') ? 2 : 1;
                ++line_;
                line_start_ = i_;
            } else if (c == ' ' || c == '\t') {
                ++i_;
            } else if (c == '#') {
                while (!AtEnd() && t_[i_] != '\n' && t_[i_] != '\r')
                    ++i_;
            } else {
                return;
            }
        }
    }

    std::string_view RunAt(std::size_t i) const {
        std::size_t j = i;
        while (j < t_.size() && IsRunChar(t_[j]))
            ++j;
        return t_.substr(i, j - i);
    }

    // The text at the cursor, quoted, for "found ..." in messages.
    std::string Found() const {
        if (AtEnd())
            return "end of file";
        const char c = t_[i_];
        if (IsRunChar(c))
            return Quote(RunAt(i_));
        const auto u = static_cast<unsigned char>(c);
        if (u < 0x20 || u >= 0x7F)
            return Describe(Utf8CodePoint(t_, i_, Utf8Length(t_, i_)));
        return Quote(t_.substr(i_, 1));
    }

    // A key or field name. A look-alike letter inside it (Cyrillic 'е' in 'sphеre')
    // is named rather than cutting the word short.
    std::string_view Word() {
        const Position p = Here();
        std::size_t j = i_, foreign = std::string_view::npos;
        bool letter = false;
        while (j < t_.size()) {
            const auto b = static_cast<unsigned char>(t_[j]);
            const std::size_t n = b >= 0x80 ? Utf8Length(t_, j) : 1;
            if (n > 1 && IsForeignLetter(Utf8CodePoint(t_, j, n))) {
                foreign = foreign == std::string_view::npos ? j : foreign;
                j += n;
            } else if (IsWordChar(t_[j]) && (j > i_ || IsLetter(t_[j]))) {
                letter = letter || IsLetter(t_[j]);
                ++j;
            } else {
                break;
            }
        }
        if (foreign != std::string_view::npos && letter)
            Fail(p, Quote(t_.substr(i_, j - i_)) + " contains " +
                        Describe(Utf8CodePoint(t_, foreign, Utf8Length(t_, foreign))));
        const std::size_t start = i_;
        if (!AtEnd() && IsLetter(t_[i_]))
            while (!AtEnd() && IsWordChar(t_[i_]))
                ++i_;
        return t_.substr(start, i_ - start);
    }

    void Expect(char c, const std::string& what) {
        SkipSpace();
        if (Peek() != c)
            Fail(Here(), "expected " + what + ", found " + Found());
        ++i_;
    }

    Number ReadNumber(std::string_view name, bool x_may_follow = false);
    Number ReadPositive(std::string_view name, std::string_view subject, bool x_may_follow = false);
    std::uint8_t ReadColorComponent(std::string_view name);
    template <typename Component> void ReadTriple(std::string_view name, Component component);
    Color ReadColor(std::string_view name);
    Sphere ReadSphere();
};

// The digits of a decimal's significand from its first nonzero digit to its last.
std::size_t SignificantDigits(std::string_view text) {
    const std::size_t e = text.find_first_of("eE");
    const std::string_view significand = text.substr(0, e);
    const std::size_t first = significand.find_first_of("123456789");
    if (first == std::string_view::npos)
        return 0;
    const std::size_t last = significand.find_last_of("123456789");
    const std::string_view run = significand.substr(first, last - first + 1);
    return run.size() - static_cast<std::size_t>(std::count(run.begin(), run.end(), '.'));
}

// A decimal number: optional sign, digits with an optional fraction, an
// optional exponent; read to the nearest double by std::strtod. Its text, which
// ScenePlaces keeps, is the exact value (DecimalsOf).
Number Parser::ReadNumber(std::string_view name, bool x_may_follow) {
    SkipSpace();
    const Position p = Here();
    const std::size_t start = i_;
    std::size_t j = i_;
    const auto digits = [&] {
        const std::size_t from = j;
        while (j < t_.size() && IsDigit(t_[j]))
            ++j;
        return j - from;
    };
    if (j < t_.size() && (t_[j] == '+' || t_[j] == '-'))
        ++j;
    std::size_t mantissa = digits();
    if (j < t_.size() && t_[j] == '.') {
        ++j;
        mantissa += digits();
    }
    const std::string_view run = RunAt(start);
    if (mantissa == 0) {
        std::string word(run.substr(run.empty() || IsLetter(run[0]) ? 0 : 1));
        for (char& c : word)
            c = (c >= 'A' && c <= 'Z') ? char(c - 'A' + 'a') : c;
        if (word == "nan" || word == "inf" || word == "infinity")
            Fail(p, Quote(run) + " is not a finite number; '" + std::string(name) +
                        "' takes a decimal number such as 1.5");
        Fail(p, "expected a number for '" + std::string(name) + "', found " + Found());
    }
    if (j < t_.size() && (t_[j] == 'e' || t_[j] == 'E')) {
        std::size_t k = j + 1;
        if (k < t_.size() && (t_[k] == '+' || t_[k] == '-'))
            ++k;
        if (k < t_.size() && IsDigit(t_[k])) {
            j = k;
            digits();
        }
    }
    if (j < t_.size() && (IsWordChar(t_[j]) || t_[j] == '.') && !(x_may_follow && t_[j] == 'x')) {
        const std::size_t sign = (run[0] == '+' || run[0] == '-') ? 1 : 0;
        if (run.size() > sign + 1 && run[sign] == '0' &&
            (run[sign + 1] == 'x' || run[sign + 1] == 'X'))
            Fail(p, Quote(run) + " is hexadecimal; numbers here are decimal, such as 1.5 or 3e-8");
        Fail(p, Quote(run) + " is not a number; numbers are decimal, such as -1.5, .5 or 3e-8");
    }
    const std::string_view text = t_.substr(start, j - start);
    if (const std::size_t significant = SignificantDigits(text);
        significant > kMaxSignificantDigits)
        Fail(p, "this number has " + std::to_string(significant) +
                    " significant digits; a number here has at most " +
                    std::to_string(kMaxSignificantDigits) +
                    ", enough for any double exactly (exact arithmetic slows with every digit)");
    // strtod, correctly rounded, in the "C" locale the program never leaves (libc++ 14 has
    // no floating-point from_chars); the text is a decimal, the lexer saw to that.
    const std::string digits_text(text[0] == '+' ? text.substr(1) : text);
    errno = 0;
    char* end = nullptr;
    const double value = std::strtod(digits_text.c_str(), &end);
    const double magnitude = std::fabs(value);
    if (errno == ERANGE || end != digits_text.c_str() + digits_text.size() ||
        (value != 0 && (magnitude < kMinMagnitude || magnitude > kMaxMagnitude)))
        Fail(p, Quote(text) + " is out of range: a number must be 0 or of magnitude 1e-30 to 1e30");
    i_ = j;
    return {value, p, text};
}

// `subject` names the value in the message: "the radius must be > 0".
Number Parser::ReadPositive(std::string_view name, std::string_view subject, bool x_may_follow) {
    const Number n = ReadNumber(name, x_may_follow);
    // "0,6": a decimal comma, where a comma can only end the number.
    if (i_ + 1 < t_.size() && t_[i_] == ',' && IsDigit(t_[i_ + 1])) {
        std::size_t k = i_ + 1;
        while (k < t_.size() && IsDigit(t_[k]))
            ++k;
        const std::string fraction(t_.substr(i_ + 1, k - i_ - 1));
        Fail(n.position, Quote(std::string(n.text) + "," + fraction) +
                             " has a decimal comma; numbers here take a point, " +
                             Quote(std::string(n.text) + "." + fraction));
    }
    if (!(n.value > 0))
        Fail(n.position, std::string(subject) + " must be > 0, found " + Quote(n.text));
    return n;
}

// An integer 0..255 written with digits only.
std::uint8_t Parser::ReadColorComponent(std::string_view name) {
    SkipSpace();
    const Position p = Here();
    const std::string_view run = RunAt(i_);
    const std::string what = "a component of '" + std::string(name) + "' ";
    if (run.empty())
        Fail(p,
             "expected a color component 0..255 for '" + std::string(name) + "', found " + Found());
    if (run[0] == '-' && run.size() > 1 && (IsDigit(run[1]) || run[1] == '.'))
        Fail(p, what + "is an integer 0..255; " + Quote(run) + " is negative");
    std::size_t n = 0;
    while (n < run.size() && IsDigit(run[n]))
        ++n;
    if (n == 0 || n != run.size())
        Fail(p, what + "is an integer 0..255 written with digits only, found " + Quote(run));
    const std::size_t first = std::min(run.find_first_not_of('0'), n - 1);
    const std::string_view significant = run.substr(first);
    int value = 0;
    for (char c : significant.substr(0, 4))
        value = value * 10 + (c - '0');
    if (significant.size() > 3 || value > 255)
        Fail(p, what + "is an integer 0..255; " + Quote(run) + " is over 255");
    i_ += run.size();
    return static_cast<std::uint8_t>(value);
}

// "(A, B, C)", calling component(k) to read the k-th value.
template <typename Component> void Parser::ReadTriple(std::string_view name, Component component) {
    const std::string key = Quote(name);
    Expect('(', "'(' to open the three components of " + key);
    for (int k = 0; k < 3; ++k) {
        if (k > 0) {
            SkipSpace();
            if (Peek() == ')')
                Fail(Here(), key + " needs 3 components, found " + std::to_string(k));
            Expect(',', "',' after component " + std::to_string(k) + " of " + key);
        }
        component(k);
    }
    SkipSpace();
    if (Peek() == ',')
        Fail(Here(), key + " needs 3 components, found more");
    Expect(')', "')' to close " + key);
}

Color Parser::ReadColor(std::string_view name) {
    std::array<std::uint8_t, 3> rgb{};
    ReadTriple(name, [&](int k) { rgb[k] = ReadColorComponent(name); });
    return {rgb[0], rgb[1], rgb[2]};
}

// "{ center = (x, y, z) radius = r color = (r, g, b) }", fields in any order.
Sphere Parser::ReadSphere() {
    SkipSpace();
    const Position open = Here();
    Expect('{', "'{' after 'sphere'");
    Sphere sphere{};
    std::array<ScenePlace, 4> place{};
    std::array<std::optional<Position>, kFields.size()> seen;
    for (;;) {
        SkipSpace();
        const Position p = Here();
        if (AtEnd())
            Fail(p,
                 "expected '}' to close the sphere opened at " + At(open) + ", found end of file");
        if (Peek() == '}') {
            ++i_;
            std::string missing;
            for (std::size_t f = 0; f < kFields.size(); ++f)
                if (!seen[f])
                    missing += (missing.empty() ? "'" : ", '") + std::string(kFields[f]) + "'";
            if (!missing.empty())
                Fail(p,
                     "this sphere has no " + missing + "; a sphere needs center, radius and color");
            if (places_ != nullptr)
                places_->spheres.push_back(place);
            return sphere;
        }
        const std::string_view field = Word();
        if (field.empty())
            Fail(p, "expected a sphere field (center, radius or color) or '}', found " + Found());
        const int f = IndexOf(field, kFields);
        if (f < 0 && IndexOf(field, kKeys) >= 0)
            Fail(p, Quote(field) +
                        " cannot appear inside a sphere; is the '}' of the sphere opened at " +
                        At(open) + " missing?");
        if (f < 0)
            Fail(p, "unknown sphere field " + Quote(field) + DidYouMean(field, kFields));
        if (seen[f])
            Fail(p, "duplicate field " + Quote(field) + " in this sphere (first given at " +
                        At(*seen[f]) + ")");
        seen[f] = p;
        Expect('=', "'=' after " + Quote(field));
        if (field == "center") {
            ReadTriple(field, [&](int k) {
                const Number n = ReadNumber(field);
                sphere.center[k] = n.value;
                place[static_cast<std::size_t>(k)] = Place(n);
            });
        } else if (field == "radius") {
            const Number n = ReadPositive(field, "the radius");
            sphere.radius = n.value;
            place[3] = Place(n);
        } else {
            sphere.color = ReadColor(field);
        }
    }
}

Scene Parser::Parse() {
    Scene scene;
    std::array<std::optional<Position>, kKeys.size()> seen;
    if (t_.substr(0, 3) == "\xEF\xBB\xBF")
        i_ = 3; // a byte-order mark, as some editors write, is not text
    for (;;) {
        SkipSpace();
        if (AtEnd())
            break;
        const Position p = Here();
        const std::string_view key = Word();
        if (key.empty() && Peek() == '}')
            Fail(p, "unexpected '}': no sphere block is open");
        if (key.empty())
            Fail(p, "expected a key (viewport_size, projection_plane_d, background_color or "
                    "sphere), found " +
                        Found());
        const int k = IndexOf(key, kKeys);
        if (k < 0 && IndexOf(key, kFields) >= 0)
            Fail(p, Quote(key) + " is a sphere field; it belongs inside sphere { ... }");
        if (k < 0)
            Fail(p, "unknown key " + Quote(key) + DidYouMean(key, kKeys));
        if (key == "sphere") {
            if (scene.spheres.size() == kMaxSpheres)
                Fail(p, "too many spheres: a scene holds at most " + std::to_string(kMaxSpheres));
            scene.spheres.push_back(ReadSphere());
            continue;
        }
        if (seen[k])
            Fail(p, "duplicate key " + Quote(key) + " (first given at " + At(*seen[k]) + ")");
        seen[k] = p;
        Expect('=', "'=' after " + Quote(key));
        if (key == "viewport_size") {
            const Number w = ReadPositive(key, "the viewport width", true);
            Expect('x', "'x' between the viewport's width and height");
            const Number h = ReadPositive(key, "the viewport height");
            scene.Vw = w.value;
            scene.Vh = h.value;
            if (places_ != nullptr) {
                places_->Vw = Place(w);
                places_->Vh = Place(h);
            }
        } else if (key == "projection_plane_d") {
            const Number d = ReadPositive(key, "d");
            scene.d = d.value;
            if (places_ != nullptr)
                places_->d = Place(d);
        } else {
            scene.background_color = ReadColor(key);
        }
    }
    for (int required : {0, 1})
        if (!seen[required])
            Fail(Here(), "missing required key '" + std::string(kKeys[required]) + "'");
    return scene;
}

// Faults of the whole text: size and emptiness (no position), NUL bytes and
// invalid UTF-8 (at the byte where they start).
void CheckText(std::string_view text, const std::string& filename) {
    const std::string prefix = filename + ": error: ";
    if (text.size() > kMaxSceneFileBytes)
        throw SceneError(prefix + "the file is larger than 1 MiB (" + std::to_string(text.size()) +
                         " bytes); a scene file holds at most " +
                         std::to_string(kMaxSceneFileBytes) + " bytes");
    if (text.empty())
        throw SceneError(prefix + "the file is empty; a scene needs at least viewport_size "
                                  "and projection_plane_d");
    // UTF-16 (as Windows editors save "Unicode"): a byte-order mark, or NULs between ASCII.
    const bool bom16 = text.size() >= 2 && ((text[0] == '\xFF' && text[1] == '\xFE') ||
                                            (text[0] == '\xFE' && text[1] == '\xFF'));
    const bool ascii16 =
        text.size() >= 4 && ((text[0] != '\0' && text[1] == '\0' && text[3] == '\0') ||
                             (text[0] == '\0' && text[1] != '\0' && text[2] == '\0'));
    if (bom16 || ascii16)
        throw SceneError(prefix + "the file looks like UTF-16; a scene file is UTF-8 text (save "
                                  "it as UTF-8, or convert it: iconv -f UTF-16 -t UTF-8)");
    int line = 1;
    std::size_t line_start = 0;
    for (std::size_t i = 0; i < text.size();) {
        const std::string at = filename + ":" + std::to_string(line) + ":" +
                               std::to_string(i - line_start + 1) + ": error: ";
        if (text[i] == '\0')
            throw SceneError(at + "the file holds a NUL byte; a scene is text");
        const std::size_t n = Utf8Length(text, i);
        if (n == 0)
            throw SceneError(at + "the file is not valid UTF-8 here");
        if (text[i] == '\n' || text[i] == '\r') {
            ++line;
            line_start =
                i + ((text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ? 2 : 1);
            i = line_start;
            continue;
        }
        i += n;
    }
}

} // namespace

Scene ParseScene(std::string_view text, const std::string& filename, ScenePlaces* places) {
    const std::string shown = PrintableName(filename);
    CheckText(text, shown);
    if (places != nullptr)
        *places = {};
    return Parser(text, shown, places).Parse();
}

SceneDecimals DecimalsOf(const ScenePlaces& places) {
    // Each text is one that ReadNumber accepted, so always a decimal.
    const auto decimal = [](const ScenePlace& place) {
        const std::optional<Decimal> value = ParseDecimal(place.text);
        if (!value)
            throw std::logic_error("not a decimal number: " + Quote(place.text));
        return *value;
    };
    SceneDecimals decimals{decimal(places.Vw), decimal(places.Vh), decimal(places.d), {}};
    for (const std::array<ScenePlace, 4>& sphere : places.spheres)
        decimals.spheres.push_back(
            {decimal(sphere[0]), decimal(sphere[1]), decimal(sphere[2]), decimal(sphere[3])});
    return decimals;
}

Scene LoadSceneFile(const std::string& path, ScenePlaces* places) {
    const std::string prefix = PrintableName(path) + ": error: ";
    long long file_size = 0;
    std::string text;
    try {
        text = ReadRegularFile(path, kMaxSceneFileBytes, file_size);
    } catch (const FileReadError& e) {
        using Kind = FileReadError::Kind;
        switch (e.kind) {
        case Kind::cannot_open:
            throw SceneError(prefix + "cannot open the scene file: " + e.what());
        case Kind::folder:
            throw SceneError(prefix + "is a folder, not a scene file");
        case Kind::not_regular:
            throw SceneError(prefix + "is not a regular file, not a scene file");
        case Kind::cannot_read:
            throw SceneError(prefix + "cannot read the scene file: " + e.what());
        }
        throw;
    }
    const std::size_t size = text.size();
    if (size > kMaxSceneFileBytes)
        throw SceneError(prefix + "the file is larger than 1 MiB (" + std::to_string(file_size) +
                         " bytes); a scene file holds at most " +
                         std::to_string(kMaxSceneFileBytes) + " bytes");
    return ParseScene(text, path, places);
}

WrittenScene ParseWrittenScene(std::string_view text, const std::string& filename,
                               ScenePlaces* places) {
    ScenePlaces own;
    ScenePlaces& p = places != nullptr ? *places : own;
    Scene scene = ParseScene(text, filename, &p);
    return {std::move(scene), DecimalsOf(p)};
}

WrittenScene LoadWrittenScene(const std::string& path, ScenePlaces* places) {
    ScenePlaces own;
    ScenePlaces& p = places != nullptr ? *places : own;
    Scene scene = LoadSceneFile(path, &p);
    return {std::move(scene), DecimalsOf(p)};
}

} // namespace cgfs
