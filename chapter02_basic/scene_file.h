#pragma once
// Scene files in the chapter's pseudoscene notation (docs/scenes.md).

#include "scene.h"

#include <stdexcept>
#include <string>
#include <string_view>

namespace cgfs {

// what() is the whole message: "FILE:LINE:COL: error: WHAT" or "FILE: error: WHAT".
struct SceneError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Parses `text`; `filename` only names it in messages.
Scene ParseScene(std::string_view text, const std::string& filename);

// Reads and parses the file at `path`.
Scene LoadSceneFile(const std::string& path);

} // namespace cgfs
