// The program around the listings: signals, then the command line, which
// writes the image file or opens the window (window_loop.cpp).

#include "chapter02_basic/program/entry.h"

#include "chapter02_basic/program/app.h"
#include "chapter02_basic/program/window_loop.h"
#include "common/system/file_replace.h"
#include "common/system/signals.h"

#include <filesystem>
#include <iostream>
#include <new>
#include <optional>

using namespace cgfs;

int cgfs::Chapter02Main(int argc, char** argv) {
    // SIGINT, SIGTERM, SIGHUP: no half-written temporary is left, whatever is running.
    QuitOnSignals(RemoveTemporaryFile);
    // Whatever RunCommandLine does not report itself is still one line and exit 1, never an abort.
    try {
        return RunCommandLine(std::vector<std::string>(argv + 1, argv + argc), std::cout, std::cerr,
                              ShowWindow);
    } catch (const std::bad_alloc&) {
        std::cerr << "chapter02_basic: error: out of memory\n";
    } catch (const std::exception& e) {
        std::cerr << "chapter02_basic: error: " << e.what() << "\n";
    }
    return 1;
}
