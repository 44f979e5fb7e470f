#pragma once
// The accuracy study's command line.

#include "bench/bench_common.h"
#include "chapter02_basic/exact/render_exact.h"
#include "chapter02_basic/program/progress.h"
#include "chapter02_basic/variants/variant.h"
#include "common/canvas.h"

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace cgfs::accuracy {

namespace fs = std::filesystem;

inline constexpr const char* kCommand =
    "cmake --preset default && cmake --build --preset default --target accuracy_study && "
    "build/default/bench/accuracy_study --write-docs docs";

struct StudyOptions {
    std::optional<std::string> docs; // --write-docs DIR
    int reps = 9;
    int default_size = 600, extreme_size = 400;
    std::string scenes_dir = CGFS_SOURCE_DIR "/chapter02_basic/scenes/extreme";
    std::vector<std::string> only; // --scene NAME, repeatable
    int threads = 1;               // --threads N: 1 keeps Listing 2-2's own loop
};

using StudyError = BenchOptionError; // bad input: exit 2

StudyOptions ParseOptions(int argc, char** argv);

} // namespace cgfs::accuracy
