#pragma once
// The window: the scene's current view at the top-left, the strip below, keys
// and mouse, and the scene file reloaded as it is edited.

#include "chapter02_basic/program/command_line.h"
#include "chapter02_basic/scene.h"

namespace cgfs {

// Returns the exit status: 0 when the reader quits, 1 without a display.
int ShowWindow(const WrittenScene& scene, const Options& options);

} // namespace cgfs
