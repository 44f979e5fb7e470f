#pragma once
// The whole program but the window: options, scene, render, image file.

#include "chapter02_basic/program/command_line.h"
#include "chapter02_basic/scene.h"
#include "chapter02_basic/variants/variant.h"
#include "common/canvas.h"

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace cgfs {

// Opens the window (failing at once when there is no display), renders the scene
// into it and shows it until the reader quits; returns the exit status.
using ShowWindowFn = std::function<int(const WrittenScene&, const Options&)>;

// The message for a canvas that does not fit in memory.
std::string OutOfMemoryMessage(int Cw, int Ch);

// Whether the canvas's proportions C_w / C_h differ from the viewport's V_w / V_h by more
// than 1% (or the viewport has none): then RunCommandLine warns that spheres come out as
// ellipses.
bool AspectsDiffer(int Cw, int Ch, const Scene& scene);

// Exit status: 0 success, 1 a failure to write or display, 2 bad input.
int RunCommandLine(const std::vector<std::string>& args, std::ostream& out, std::ostream& err,
                   const ShowWindowFn& show_window);

} // namespace cgfs
