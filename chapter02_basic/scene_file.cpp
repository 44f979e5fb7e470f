#include "scene_file.h"

namespace cgfs {

// PROVISIONAL: replaced by the parser.
Scene ParseScene(std::string_view, const std::string& filename) {
    throw SceneError(filename + ": error: scene files are not supported yet");
}

Scene LoadSceneFile(const std::string& path) { return ParseScene({}, path); }

} // namespace cgfs
