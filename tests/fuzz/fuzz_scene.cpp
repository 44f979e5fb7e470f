// libFuzzer target: any bytes either parse or raise SceneError; what parses
// renders at 8 x 8 in every variant and every view, the exact image's filter and
// GMP included, even where CheckRange would refuse it (out of range must still
// not crash), and the probe prints two of its pixels in every variant. The fast
// exact image must equal the reference one, at 8 x 8 and at 13 x 9, and the exact
// views theirs made in rationals alone, at 7 x 5.

#include "chapter02_basic/exact/fast/render_exact_fast.h"
#include "chapter02_basic/program/scene_file.h"
#include "chapter02_basic/variants/probe.h"
#include "chapter02_basic/variants/variant.h"
#include "chapter02_basic/variants/views.h"

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    cgfs::WrittenScene scene; // exact takes the file as written
    try {
        scene = cgfs::ParseWrittenScene(std::string_view(reinterpret_cast<const char*>(data), size),
                                        "fuzz.scene");
    } catch (const cgfs::SceneError&) {
        return 0;
    }
    bool exact = true;
    for (auto [Cw, Ch] : {std::pair{8, 8}, std::pair{13, 9}}) {
        cgfs::Canvas reference(Cw, Ch), fast(Cw, Ch);
        try {
            cgfs::RenderExact(scene, reference);
        } catch (const std::invalid_argument&) {
            exact = false; // a scene the exact image refuses (NaN, d <= 0): RenderView covers it
            break;
        }
        cgfs::RenderExactFast(scene, fast);
        if (cgfs::DifferingPixels(reference, fast) != 0)
            __builtin_trap();
    }
    // The exact views, filtered, must equal their rationals' own.
    for (cgfs::View view : {cgfs::View::discriminant, cgfs::View::regions, cgfs::View::depth}) {
        if (!exact)
            break;
        cgfs::Canvas filtered(7, 5), rational(7, 5);
        cgfs::ViewStats f, r;
        cgfs::RenderView(view, {cgfs::Precision::exact, cgfs::Quadratic::book}, scene, filtered, &f,
                         {});
        cgfs::RenderExactViewUnfiltered(view, scene, rational, &r);
        if (cgfs::DifferingPixels(filtered, rational) != 0 || f.t_near != r.t_near ||
            f.t_far != r.t_far)
            __builtin_trap();
    }
    cgfs::Canvas canvas(8, 8);
    for (const cgfs::Variant& variant : cgfs::AllVariants()) {
        for (cgfs::View view : cgfs::AllViews())
            cgfs::RenderView(view, variant, scene, canvas, nullptr, {});
        for (auto [x, y] : {std::pair{0, 0}, std::pair{-4, 3}}) {
            std::ostringstream out;
            cgfs::PrintProbe(out, scene, 8, 8, x, y, variant);
        }
    }
    return 0;
}
