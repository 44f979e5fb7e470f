// The exact image of the scene as written (docs/exact.md, "The scene as written"): each
// number's decimal read exactly, and RenderExact against a renderer of this file's own that
// takes each number's literal text to an integer over a power of ten and makes Listing 2-4's
// decisions in GMP integers, with no filter and no rationals.

#include "chapter02_basic/exact/decimal.h"
#include "chapter02_basic/exact/exact_numbers.h"
#include "chapter02_basic/exact/rational.h"
#include "chapter02_basic/exact/render_exact.h"
#include "chapter02_basic/program/app.h"
#include "chapter02_basic/program/scene_file.h"
#include "chapter02_basic/variants/variant.h"
#include "common/image_file.h"
#include "tests/fresh_folder.h"

#include <doctest/doctest.h>

#include <cmath>

#include <gmpxx.h>
#include <utility>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace cgfs;

namespace {

const std::string kScenes = CGFS_SOURCE_DIR "/chapter02_basic/scenes/";

// Every shipped scene file: the chapter's scenes, then the extreme ones.
std::vector<std::string> SceneFiles() {
    std::vector<std::string> files;
    for (const std::string& folder : {kScenes, kScenes + "extreme/"})
        for (const auto& entry : std::filesystem::directory_iterator(folder))
            if (entry.path().extension() == ".scene")
                files.push_back(entry.path().string());
    std::sort(files.begin(), files.end());
    return files;
}

// A literal's value as digits / 10^scale, read by this file alone: sign, digits, '.', an
// exponent.
struct Literal {
    mpz_class digits;
    long scale = 0;
};
Literal ReadLiteral(const std::string& text) {
    std::size_t e = text.find_first_of("eE");
    const std::string mantissa = text.substr(0, e);
    Literal literal;
    std::string digits;
    bool fraction = false;
    for (char c : mantissa) {
        if (c == '.')
            fraction = true;
        else if (c >= '0' && c <= '9') {
            digits += c;
            literal.scale += fraction;
        }
    }
    literal.digits = mpz_class(digits, 10);
    if (mantissa[0] == '-')
        literal.digits = -literal.digits;
    if (e != std::string::npos)
        literal.scale -= std::stol(text.substr(e + 1));
    return literal;
}

mpq_class ValueOf(const Literal& literal) {
    mpz_class power;
    mpz_ui_pow_ui(power.get_mpz_t(), 10, static_cast<unsigned long>(std::labs(literal.scale)));
    mpq_class q =
        literal.scale >= 0 ? mpq_class(literal.digits, power) : mpq_class(literal.digits * power);
    q.canonicalize();
    return q;
}

// The scene file with every number times 10^P, an integer: the texts where ScenePlaces says
// the file has them, each checked against the file's own line and column.
struct IntegerScene {
    mpz_class Vw, Vh, d;
    std::vector<std::array<mpz_class, 4>> spheres; // center x, y, z, then radius
    WrittenScene written;                          // the parser's, for RenderExact
};

IntegerScene ReadIntegers(const std::string& file) {
    ScenePlaces places;
    IntegerScene s;
    s.written = LoadWrittenScene(file, &places);
    std::ifstream in(file);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);)
        lines.push_back(line);
    std::vector<const ScenePlace*> all = {&places.Vw, &places.Vh, &places.d};
    for (const auto& sphere : places.spheres)
        for (const ScenePlace& place : sphere)
            all.push_back(&place);
    std::vector<Literal> literals;
    long P = 0;
    for (const ScenePlace* place : all) {
        REQUIRE(place->line >= 1);
        REQUIRE(lines.at(static_cast<std::size_t>(place->line - 1))
                    .compare(static_cast<std::size_t>(place->col - 1), place->text.size(),
                             place->text) == 0);
        literals.push_back(ReadLiteral(place->text));
        P = std::max(P, literals.back().scale);
    }
    std::vector<mpz_class> n;
    for (const Literal& literal : literals) {
        mpz_class power;
        mpz_ui_pow_ui(power.get_mpz_t(), 10, static_cast<unsigned long>(P - literal.scale));
        n.push_back(literal.digits * power);
    }
    s.Vw = n[0];
    s.Vh = n[1];
    s.d = n[2];
    for (std::size_t i = 3; i + 3 < n.size(); i += 4)
        s.spheres.push_back({n[i], n[i + 1], n[i + 2], n[i + 3]});
    return s;
}

// sign(p + sigma sqrt(X)), X >= 0.
int SignAddSqrt(const mpz_class& p, int sigma, const mpz_class& X) {
    if (sigma == 0 || sgn(X) == 0)
        return sgn(p);
    if (sgn(p) == 0 || sgn(p) == sigma)
        return sigma;
    return sgn(p) * sgn(mpz_class(p * p - X));
}

// sign(p + sigma sqrt(X) + tau sqrt(Y)): L = p + sigma sqrt(X) against -tau sqrt(Y).
int SignAddTwoSqrts(const mpz_class& p, int sigma, const mpz_class& X, int tau,
                    const mpz_class& Y) {
    const int sL = SignAddSqrt(p, sigma, X);
    const int sR = sgn(Y) == 0 ? 0 : -tau;
    if (sR == 0)
        return sL;
    if (sL == 0)
        return -sR;
    if (sL != sR)
        return sL;
    // Both of one sign: the larger square wins; L^2 - Y = p^2 + X - Y + 2 p sigma sqrt(X).
    return sL * SignAddSqrt(p * p + X - Y, sigma * sgn(p), 4 * p * p * X);
}

// Listing 2-2 to 2-5 on the integers: with K = Cw Ch, the ray K 10^P D is (x Ch Vw, y Cw Vh,
// K d), and a root t of E12 is K (B +- sqrt(B^2 - A Q)) / A, A = <D, D>, B = <C, D>,
// Q = <C, C> - r^2 in these units. t_min <= t is K (B +- sqrt) >= A; t < closest_t compares
// B +- sqrt, A being common. Listing 2-4's loop as printed: t1, then t2, strict <.
Canvas RenderIntegers(const IntegerScene& s, int Cw, int Ch) {
    Canvas canvas(Cw, Ch);
    const mpz_class K = Cw * Ch;
    ForEachCanvasPixel(Cw, Ch, [&](int x, int y) {
        const mpz_class D[3] = {x * Ch * s.Vw, y * Cw * s.Vh, K * s.d};
        const mpz_class A = D[0] * D[0] + D[1] * D[1] + D[2] * D[2];
        int closest = -1, closest_sign = 0;
        mpz_class closest_B, closest_disc;
        for (std::size_t i = 0; i < s.spheres.size(); ++i) {
            const auto& [cx, cy, cz, r] = s.spheres[i];
            const mpz_class B = cx * D[0] + cy * D[1] + cz * D[2];
            const mpz_class Q = cx * cx + cy * cy + cz * cz - r * r;
            const mpz_class disc = B * B - A * Q;
            if (sgn(disc) < 0)
                continue; // Listing 2-5: inf, inf
            for (const int sign : {+1, -1}) {
                if (SignAddSqrt(K * B - A, sign, K * K * disc) < 0)
                    continue;
                if (closest >= 0 &&
                    SignAddTwoSqrts(B - closest_B, sign, disc, -closest_sign, closest_disc) >= 0)
                    continue;
                closest = static_cast<int>(i);
                closest_sign = sign;
                closest_B = B;
                closest_disc = disc;
            }
        }
        canvas.PutPixel(x, y,
                        closest < 0
                            ? s.written.scene.background_color
                            : s.written.scene.spheres[static_cast<std::size_t>(closest)].color);
    });
    return canvas;
}

// RenderExact of the scene as written against RenderIntegers, every pixel.
void CheckAgainstIntegers(const std::string& file, int Cw, int Ch) {
    CAPTURE(file);
    CAPTURE(Cw);
    CAPTURE(Ch);
    const IntegerScene s = ReadIntegers(file);
    Canvas exact(Cw, Ch);
    ExactImageStats stats;
    RenderExact(s.written, exact, &stats, {});
    CHECK(DifferingPixels(exact, RenderIntegers(s, Cw, Ch)) == 0);
    // The filter still decides almost every pixel.
    CHECK(stats.pixels_settled_exactly * 16 <= stats.pixels + 128);
}

std::string WriteScene(const std::string& name, const std::string& text) {
    const std::string file = (FreshFolder("decimal_exact_" + name) / (name + ".scene")).string();
    std::ofstream(file) << text;
    return file;
}

// The double the scene parser reads a text as.
double Parsed(const std::string& text) {
    return ParseScene("viewport_size = 1 x 1\nprojection_plane_d = 1\nsphere { center = (" + text +
                          ", 0, 3) radius = 1 color = (1, 2, 3) }\n",
                      "t.scene")
        .spheres[0]
        .center.x;
}

} // namespace

TEST_CASE("decimal: a number's text is its value exactly, digits times a power of ten") {
    CHECK(ParseDecimal("0.1") == Decimal{false, "1", -1});
    CHECK(ParseDecimal("1e-30") == Decimal{false, "1", -30});
    CHECK(ParseDecimal("-2.50") == Decimal{true, "25", -1});
    CHECK(ParseDecimal("+2E+3") == Decimal{false, "2", 3});
    CHECK(ParseDecimal(".5") == Decimal{false, "5", -1});
    CHECK(ParseDecimal("5.") == Decimal{false, "5", 0});
    CHECK(ParseDecimal("007.0300e2") == Decimal{false, "703", 0});
    CHECK(ParseDecimal("1000") == Decimal{false, "1", 3});
    CHECK(ParseDecimal("-0.000") == Decimal{}); // zero has no sign
    CHECK(ParseDecimal("0e99999999999999999999") == Decimal{});
    for (const char* bad : {"", "-", ".", "e5", "1e", "1e+", "1.2.3", "1x", "inf", "0x1p3", "1 "})
        CHECK_FALSE(ParseDecimal(bad).has_value());
    CHECK(Rational(*ParseDecimal("0.1")) == mpq_class(1, 10));
    CHECK(Rational(*ParseDecimal("-1.25e-3")) == mpq_class(-1, 800));
    CHECK(Rational(*ParseDecimal("3e2")) == 300);
    // The double 0.1 is not the decimal 0.1.
    CHECK(mpq_class(0.1) != Rational(*ParseDecimal("0.1")));
}

TEST_CASE("decimal: the nearest double of a decimal is what the parser reads") {
    std::mt19937_64 rng(20261216);
    std::vector<std::string> texts = {
        "0.1", "0.3", "1e-30", "1e30", "9007199254740993", "9007199254740995",
        // Halfway between 1 and its successor: ties to even (1); just above it: the successor.
        "1.00000000000000011102230246251565404236316680908203125",
        "1.000000000000000111022302462515654042363166809082031250001", "2.5e-8", "0.45"};
    for (int i = 0; i < 3000; ++i) {
        std::string digits = std::to_string(rng() % 1000000007ULL) + std::to_string(rng());
        digits.resize(1 + rng() % digits.size());
        const int exponent = static_cast<int>(rng() % 61) - 30 - static_cast<int>(digits.size());
        texts.push_back((rng() % 2 ? "-" : "") + digits + "e" + std::to_string(exponent));
    }
    for (const std::string& text : texts) {
        CAPTURE(text);
        const double nearest = NearestDouble(Rational(*ParseDecimal(text)));
        if (nearest != 0 &&
            (std::fabs(nearest) < kMinMagnitude || std::fabs(nearest) > kMaxMagnitude))
            continue; // the parser refuses it (range checked elsewhere)
        CHECK(nearest == Parsed(text));
    }
}

TEST_CASE("decimal: every shipped scene's decimals are its numbers as written") {
    for (const std::string& file : SceneFiles()) {
        CAPTURE(file);
        ScenePlaces places;
        const Scene scene = LoadSceneFile(file, &places);
        const SceneDecimals decimals = DecimalsOf(places);
        const ExactNumbers numbers =
            NumbersOf(WrittenScene(scene, decimals)); // each rounds to its double
        REQUIRE(numbers.spheres.size() == places.spheres.size());
        CHECK(numbers.Vw == ValueOf(ReadLiteral(places.Vw.text)));
        CHECK(numbers.Vh == ValueOf(ReadLiteral(places.Vh.text)));
        CHECK(numbers.d == ValueOf(ReadLiteral(places.d.text)));
        for (std::size_t i = 0; i < numbers.spheres.size(); ++i)
            for (std::size_t k = 0; k < 4; ++k)
                CHECK(numbers.spheres[i][k] == ValueOf(ReadLiteral(places.spheres[i][k].text)));
    }
    // Without decimals, the doubles themselves: the built-in scene is integers.
    CHECK(NumbersOf(Figure2_10Scene()).spheres.at(0)[1] == -1);
}

TEST_CASE("decimal: decimals that are not the scene's are refused") {
    ScenePlaces places;
    const Scene scene = LoadSceneFile(kScenes + "extreme/crossing_plane.scene", &places);
    SceneDecimals decimals = DecimalsOf(places);
    decimals.spheres[2][3] = *ParseDecimal("0.31");
    CHECK_THROWS_WITH_AS(NumbersOf(WrittenScene(scene, decimals)),
                         "the scene's decimals are not its numbers: sphere 2 radius 0.3 is not "
                         "its decimal rounded",
                         std::invalid_argument);
    decimals.spheres.pop_back();
    CHECK_THROWS_AS(NumbersOf(WrittenScene(scene, decimals)), std::invalid_argument);
    decimals = DecimalsOf(places);
    decimals.Vw = *ParseDecimal("1e99999999"); // no double is near it
    CHECK_THROWS_AS(NumbersOf(WrittenScene(scene, decimals)), std::invalid_argument);
    // A decimal that rounds to the scene's double is its number, though not that double.
    decimals = DecimalsOf(places);
    decimals.spheres[2][3] = *ParseDecimal("0.30000000000000000001");
    CHECK(NumbersOf(WrittenScene(scene, decimals)).spheres[2][3] ==
          mpq_class(mpz_class("30000000000000000001"), mpz_class("100000000000000000000")));
}

TEST_CASE("decimal exact: crossing_plane's six rays that leave green at exactly t = 1 hit it") {
    // Green (0.3, -0.3, 0.9), r = 0.3: at 400 x 400, V = (x, y, 400) / 400 is on it where
    // (x - 120)^2 + (y + 120)^2 = 12800, and t1 = 1 there; Listing 2-4 counts t = t_min.
    ScenePlaces places;
    const Scene scene = LoadSceneFile(kScenes + "extreme/crossing_plane.scene", &places);
    const SceneDecimals decimals = DecimalsOf(places);
    const Color green{0, 255, 0};
    for (const auto& item :
         {std::pair{8, -136}, {8, -104}, {40, -200}, {40, -40}, {104, -8}, {136, -8}}) {
        const auto& x = std::get<0>(item);
        const auto& y = std::get<1>(item);
        CAPTURE(x);
        CAPTURE(y);
        const ExactTrace trace = TraceRayExact(WrittenScene(scene, decimals), 400, 400, x, y);
        CHECK(trace.sphere == 2);
        CHECK(trace.t == 1);
        CHECK(trace.color == green);
    }
    // The doubles of those decimals leave (40, -200) a hair before t = 1: the exact image
    // of the doubles paints it background, double/stable happens to paint it green.
    CHECK(TraceRayExact(scene, 400, 400, 40, -200).sphere == -1);
    Canvas stable(400, 400);
    RenderVariant({Precision::double_, Quadratic::stable}, scene, stable);
    CHECK(stable.At(ScreenX(400, 40), ScreenY(400, -200)) == green);
    Canvas exact(400, 400);
    RenderExact(WrittenScene(scene, decimals), exact, nullptr, {});
    CHECK(exact.At(ScreenX(400, 40), ScreenY(400, -200)) == green);
}

TEST_CASE("decimal exact: spheres repeat only when equal as written") {
    // 0.1 and 0.10000000000000000001 round to one double, yet the second sphere is larger
    // and, sharing the center, nearer on every pixel it covers: it must not be left out.
    const std::string file = WriteScene("repeat", "viewport_size = 1 x 1\nprojection_plane_d = 1\n"
                                                  "sphere { center = (0, 0, 3) radius = 0.1 "
                                                  "color = (255, 0, 0) }\n"
                                                  "sphere { center = (0, 0, 3) radius = "
                                                  "0.10000000000000000001 color = (0, 0, 255) }\n");
    const IntegerScene s = ReadIntegers(file);
    Canvas exact(32, 32), doubles(32, 32);
    RenderExact(s.written, exact, nullptr, {});
    RenderExact(s.written.scene, doubles);
    CHECK(DifferingPixels(exact, RenderIntegers(s, 32, 32)) == 0);
    const Color red{255, 0, 0}, blue{0, 0, 255};
    CHECK(std::count(exact.Pixels().begin(), exact.Pixels().end(), red) == 0);
    CHECK(std::count(exact.Pixels().begin(), exact.Pixels().end(), blue) > 0);
    CHECK(std::count(doubles.Pixels().begin(), doubles.Pixels().end(), blue) == 0);
}

TEST_CASE("decimal exact: the same image on 1, 2 and 3 threads") {
    for (const char* name : {"extreme/decimal_ties", "extreme/decimal_tangents"}) {
        CAPTURE(name);
        const IntegerScene s = ReadIntegers(kScenes + name + ".scene");
        Canvas one(61, 47);
        RenderExact(s.written, one, nullptr, {});
        for (const int threads : {2, 3}) {
            Canvas many(61, 47);
            RenderExact(s.written, many, nullptr, RenderControl{threads, nullptr, nullptr});
            CHECK(DifferingPixels(one, many) == 0);
        }
    }
}

TEST_CASE("decimal exact: the command line renders and probes the scene as written") {
    const std::filesystem::path dir = FreshFolder("decimal_exact_command_line");
    const std::string scene = kScenes + "extreme/crossing_plane.scene";
    const std::string image = (dir / "exact.png").string();
    const auto no_window = [](const WrittenScene&, const Options&) { return 1; };
    std::ostringstream out, err;
    REQUIRE(RunCommandLine({scene, "--size", "400x400", "--precision", "exact", "-o", image}, out,
                           err, no_window) == 0);
    const IntegerScene s = ReadIntegers(scene);
    Canvas expected(400, 400);
    RenderExact(s.written, expected, nullptr, {});
    CHECK(DifferingPixels(ReadPNG(image), expected) == 0);
    std::ostringstream probe;
    REQUIRE(
        RunCommandLine({scene, "--size", "400x400", "--precision", "exact", "--probe", "40,-200"},
                       probe, err, no_window) == 0);
    CHECK(probe.str().find("(3/10, -3/10, 9/10)") != std::string::npos);
    CHECK(probe.str().find("closest_sphere                      2") != std::string::npos);
}

TEST_CASE("decimal exact: RenderExact equals this file's integer renderer, small canvases") {
    // Every shipped scene, even and odd sizes; the slow suite does 200, 400 and 201 x 151.
    for (const std::string& file : SceneFiles())
        for (const auto& [Cw, Ch] : {std::pair{40, 30}, {31, 23}})
            CheckAgainstIntegers(file, Cw, Ch);
}

TEST_SUITE("slow") {
    TEST_CASE("decimal exact: RenderExact equals the unfiltered integer renderer, 200 to 400") {
        // Under an emulator (CGFS_EMULATED), where GMP is some 15 times slower, the odd size only.
        const bool emulated = std::getenv("CGFS_EMULATED") != nullptr;
        for (const std::string& file : SceneFiles())
            for (const auto& [Cw, Ch] : {std::pair{200, 200}, {400, 400}, {201, 151}})
                if (!emulated || Cw == 201)
                    CheckAgainstIntegers(file, Cw, Ch);
    }
}
