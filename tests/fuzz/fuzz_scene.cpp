// libFuzzer target: any bytes either parse or raise SceneError; what parses
// renders at 8 x 8 in the book's formula in double, float and long double.

#include "scene_file.h"
#include "variant.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    cgfs::Scene scene;
    try {
        scene = cgfs::ParseScene(std::string_view(reinterpret_cast<const char*>(data), size),
                                 "fuzz.scene");
    } catch (const cgfs::SceneError&) {
        return 0;
    }
    cgfs::Canvas canvas(8, 8);
    for (const cgfs::Variant& variant :
         {cgfs::Variant{}, cgfs::Variant{cgfs::Precision::float_, cgfs::Quadratic::book},
          cgfs::Variant{cgfs::Precision::long_double, cgfs::Quadratic::book}})
        cgfs::RenderVariant(variant, scene, canvas);
    return 0;
}
