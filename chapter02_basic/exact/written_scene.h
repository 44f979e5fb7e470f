#pragma once
// The scene as written (docs/exact.md, "The scene as written"): the doubles the listings
// take and, for a scene read from text, every number exactly as the text writes it, which
// the exact image takes. A scene built in code has no text: its doubles are its numbers.

#include "chapter02_basic/exact/decimal.h"
#include "chapter02_basic/scene.h"

#include <optional>
#include <utility>

namespace cgfs {

struct WrittenScene {
    Scene scene;
    std::optional<SceneDecimals> decimals; // none: the doubles are the numbers

    WrittenScene() = default;
    // A scene built in code, taken by any render as it stands (hence implicit).
    WrittenScene(Scene doubles) : scene(std::move(doubles)) {}
    WrittenScene(Scene doubles, SceneDecimals written)
        : scene(std::move(doubles)), decimals(std::move(written)) {}
};

} // namespace cgfs
