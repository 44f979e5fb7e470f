#pragma once
// Scene files in the chapter's pseudoscene notation (docs/scenes.md).

#include "chapter02_basic/exact/written_scene.h"
#include "chapter02_basic/scene.h"

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace cgfs {

// What a scene file may hold; larger files and more spheres are refused.
constexpr std::size_t kMaxSceneFileBytes = std::size_t{1} << 20; // 1 MiB
constexpr std::size_t kMaxSpheres = 10000;

// A number in a scene is 0 or of magnitude within [kMinMagnitude, kMaxMagnitude],
// so that the squares and products of Listing 2-5 stay finite and normal in double.
constexpr double kMinMagnitude = 1e-30;
constexpr double kMaxMagnitude = 1e30;

// A number has at most this many significant digits: enough to write any double of that
// range exactly, and a bound on what --precision exact, whose cost grows with the digits,
// may be given.
constexpr std::size_t kMaxSignificantDigits = 150;

// what() is the whole message: "FILE:LINE:COL: error: WHAT" or "FILE: error: WHAT".
struct SceneError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Where a number was written, and as what text: kept beside the chapter's Scene
// (which holds only the book's data) for messages about its value.
struct ScenePlace {
    int line = 0, col = 0;
    std::string text;
};
struct ScenePlaces {
    ScenePlace Vw, Vh, d;
    std::vector<std::array<ScenePlace, 4>> spheres; // center x, y, z, then radius
};

// Parses `text`; `filename` only names it in messages. Fills `places` when given.
Scene ParseScene(std::string_view text, const std::string& filename, ScenePlaces* places = nullptr);

// Reads and parses the file at `path`.
Scene LoadSceneFile(const std::string& path, ScenePlaces* places = nullptr);

// The numbers exactly as the places' texts write them, for --precision exact: the scene
// as written, which the doubles of Scene only approximate (0.1 is not a double).
SceneDecimals DecimalsOf(const ScenePlaces& places);

// The scene as written: its doubles and its decimals. Throws as ParseScene and
// LoadSceneFile do; fills `places` when given.
WrittenScene ParseWrittenScene(std::string_view text, const std::string& filename,
                               ScenePlaces* places = nullptr);
WrittenScene LoadWrittenScene(const std::string& path, ScenePlaces* places = nullptr);

} // namespace cgfs
