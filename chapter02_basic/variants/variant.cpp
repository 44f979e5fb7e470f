#include "chapter02_basic/variants/variant.h"

#include "chapter02_basic/exact/fast/render_exact_fast.h"
#include "chapter02_basic/parallel/render_parallel.h"
#include "chapter02_basic/render.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

namespace cgfs {

namespace {

const MagnitudeRange kEveryFiniteDouble{std::numeric_limits<double>::denorm_min(),
                                        std::numeric_limits<double>::max()};

std::string Shortest(double v) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
    return std::string(buffer, result.ptr);
}

std::string RangeText(const MagnitudeRange& range) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "[%g, %g]", range.min, range.max);
    return buffer;
}

// One scene number and how a message names it.
struct Value {
    std::string name;
    double v;
    bool positive; // radius, Vw, Vh, d must be > 0; a center coordinate may be 0, or tiny
    bool Within(const MagnitudeRange& range) const {
        return positive ? range.Holds(v) : range.HoldsCenter(v);
    }
};

std::vector<Value> SceneValues(const Scene& scene) {
    std::vector<Value> values = {{"viewport_size Vw", scene.Vw, true},
                                 {"viewport_size Vh", scene.Vh, true},
                                 {"projection_plane_d", scene.d, true}};
    for (std::size_t i = 0; i < scene.spheres.size(); i++) {
        const Sphere& s = scene.spheres[i];
        const std::string sphere = "sphere " + std::to_string(i) + " ";
        values.push_back({sphere + "center x", s.center.x, false});
        values.push_back({sphere + "center y", s.center.y, false});
        values.push_back({sphere + "center z", s.center.z, false});
        values.push_back({sphere + "radius", s.radius, true});
    }
    return values;
}

bool Holds(Precision precision, const std::vector<Value>& values) {
    const MagnitudeRange range = StatedRange(precision);
    for (const Value& value : values)
        if (!value.Within(range))
            return false;
    return true;
}

} // namespace

MagnitudeRange DerivedRange(Precision precision) {
    switch (precision) {
    case Precision::float_:
        return DerivedRange<float>();
    case Precision::double_:
        return DerivedRange<double>();
    case Precision::long_double:
        return DerivedRange<long double>();
    case Precision::exact:
        break;
    }
    return kEveryFiniteDouble; // rationals neither overflow nor underflow
}

MagnitudeRange StatedRange(Precision precision) {
    switch (precision) {
    case Precision::float_:
        return {1e-7, 1e9};
    case Precision::double_:
        return {1e-70, 1e70};
    case Precision::long_double: {
        // x87's 15-bit exponent holds every double; a 64-bit long double is a double.
        const MagnitudeRange derived = DerivedRange<long double>();
        return derived.min <= kEveryFiniteDouble.min && derived.max >= kEveryFiniteDouble.max
                   ? kEveryFiniteDouble
                   : StatedRange(Precision::double_);
    }
    case Precision::exact:
        break;
    }
    return kEveryFiniteDouble;
}

std::optional<std::string> CheckRange(const Variant& variant, const Scene& scene) {
    const std::vector<Value> values = SceneValues(scene);
    for (const Value& value : values) {
        if (!std::isfinite(value.v))
            return value.name + " " + Shortest(value.v) + " is not a finite number";
        if (value.positive && !(value.v > 0))
            return value.name + " " + Shortest(value.v) + " must be > 0";
    }
    const MagnitudeRange range = StatedRange(variant.precision);
    for (const Value& value : values) {
        if (value.Within(range))
            continue;
        std::string message = value.name + " " + Shortest(value.v) +
                              " is outside the range of --precision " + Name(variant.precision) +
                              ", magnitudes " + RangeText(range);
        for (Precision wider :
             {Precision::float_, Precision::double_, Precision::long_double, Precision::exact})
            if (Holds(wider, values))
                return message + "; --precision " + Name(wider) + " holds this scene";
        return message;
    }
    return std::nullopt;
}

void RenderVariant(const Variant& variant, const WrittenScene& written, Canvas& canvas,
                   const RenderControl& control) {
    if (variant.precision == Precision::exact)
        return RenderExactFast(written, canvas, nullptr, control);
    const Scene& scene = written.scene;
    WithFormula(variant, [&]<typename T, typename Formula>() {
        if (control.Plain())
            Render<T, Formula>(scene, canvas);
        else
            RenderParallel<T, Formula>(scene, canvas, control);
    });
}

} // namespace cgfs
