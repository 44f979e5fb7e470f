// libFuzzer target: any bytes either parse or raise SceneError; what parses
// renders at 8 x 8 in every variant, the exact image's filter and GMP included,
// even where CheckRange would refuse it (out of range must still not crash).

#include "program/scene_file.h"
#include "variants/variant.h"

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
    for (const cgfs::Variant& variant : cgfs::AllVariants())
        cgfs::RenderVariant(variant, scene, canvas);
    return 0;
}
