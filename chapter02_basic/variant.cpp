#include "variant.h"

#include "render.h"

#include <stdexcept>

namespace cgfs {

// PROVISIONAL: only the book's formula in the three floating-point types.
std::optional<std::string> CheckRange(const Variant&, const Scene&) { return std::nullopt; }

void RenderVariant(const Variant& variant, const Scene& scene, Canvas& canvas) {
    if (variant.quadratic != Quadratic::book || variant.precision == Precision::exact)
        throw std::logic_error("variant " + Name(variant) + " is not built yet");
    switch (variant.precision) {
    case Precision::float_:
        return Render<float>(scene, canvas);
    case Precision::double_:
        return Render<double>(scene, canvas);
    case Precision::long_double:
        return Render<long double>(scene, canvas);
    case Precision::exact:
        break;
    }
}

} // namespace cgfs
