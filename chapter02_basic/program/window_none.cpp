// ShowWindow for a build without the window (CMake's CGFS_WINDOW=OFF: no SDL2 needed).

#include "chapter02_basic/program/window_loop.h"

#include <iostream>

namespace cgfs {

int ShowWindow(const WrittenScene&, const Options& options) {
    std::cerr << "chapter02_basic: error: this build has no window (configured with "
                 "CGFS_WINDOW=OFF); write the image to a file instead: "
              << FileCommand(options) << "\n";
    return 1;
}

} // namespace cgfs
