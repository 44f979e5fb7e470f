#include "bench/accuracy/options.h"

#include "chapter02_basic/exact/fast/render_exact_fast.h"
#include "chapter02_basic/program/progress.h"
#include "chapter02_basic/program/scene_file.h"
#include "chapter02_basic/variants/variant.h"
#include "common/image_file.h"
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gmpxx.h>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace cgfs::accuracy {

namespace {

const char* kUsage =
    R"(Usage: accuracy_study [--write-docs DIR] [--reps N] [--size N] [--scenes DIR]
                      [--scene NAME]... [--threads N]

Renders the Figure 2-10 scene at 600 x 600 and every extreme scene at N x N
(default 400) with every variant, and prints per variant and scene the median
milliseconds per frame, millions of rays per second, and the pixels that differ
from the exact image.

  --write-docs DIR   also write DIR/accuracy.md and the error maps DIR/images/error_*.png
  --reps N           timed renders per variant and scene after one warm-up, odd, 1..99 (default 9)
  --size N           side of the extreme scenes' canvas, 1..4096 (default 400)
  --scenes DIR       the extreme scenes (default: the source tree's chapter02_basic/scenes/extreme)
  --scene NAME       only this scene (figure_2_10 or an extreme scene's name); repeatable
  --threads N        render each image on N threads, 1..256 (default 1, Listing 2-2 itself)
)";

} // namespace

StudyOptions ParseOptions(int argc, char** argv) {
    StudyOptions options;
    for (int i = 1; i < argc; i++) {
        const std::string arg = argv[i];
        const auto value = [&] { return OptionValue(argc, argv, i); };
        if (arg == "-h" || arg == "--help") {
            std::cout << kUsage;
            std::exit(0);
        } else if (arg == "--write-docs") {
            options.docs = value();
        } else if (arg == "--reps") {
            options.reps = ParseReps(value(), 99);
        } else if (arg == "--size") {
            options.extreme_size = ParseInt(arg, value(), 1, 4096);
        } else if (arg == "--scenes") {
            options.scenes_dir = value();
        } else if (arg == "--scene") {
            options.only.push_back(value());
        } else if (arg == "--threads") {
            options.threads = ParseInt(arg, value(), 1, 256);
        } else {
            throw StudyError("unknown option '" + arg + "'");
        }
    }
    if (options.docs && !options.only.empty())
        throw StudyError(
            "--scene cannot be combined with --write-docs: the page covers every scene");
    return options;
}

} // namespace cgfs::accuracy
