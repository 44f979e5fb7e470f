#pragma once
// The options of chapter02_basic; see Usage() or --help.

#include "chapter02_basic/diagrams/diagram.h"
#include "chapter02_basic/square/fill.h"
#include "chapter02_basic/variants/variant.h"
#include "chapter02_basic/variants/views.h"

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace cgfs {

// A bad command line; what() is the message without the program's name.
struct UsageError : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

constexpr int kMaxCanvasSide = 16384;
constexpr int kMaxThreads = 256;

// The machine's hardware threads, 1 when it does not say.
int DefaultThreads();

struct Options {
    std::optional<std::string> scene_path; // the built-in Figure 2-10 scene when absent
    std::optional<std::string> output;     // a .png or .ppm file; the window when absent
    int Cw = 600, Ch = 600;
    Variant variant;                          // --precision, --quadratic
    View view = View::image;                  // --view
    Fill fill;                                // --fill: how a pixel's square is filled
    bool fill_given = false;                  // --fill: --view error measures the fill
    int threads = DefaultThreads();           // --threads
    std::optional<std::pair<int, int>> probe; // --probe X,Y in canvas coordinates
    std::optional<DiagramPlane> diagram;      // --diagram side|top, with -o FILE.svg
    bool force = false;                       // --force: -o replaces a write-protected file
    bool time = false;                        // --time: -o prints the render's time
    bool no_times = false;                    // --no-times: the window shows no times
    bool help = false, version = false;
};

Options ParseCommandLine(const std::vector<std::string>& args);

// The command that writes what the window would have shown, for a machine without a display:
// "chapter02_basic SCENE --precision exact --view depth -o picture.png".
std::string FileCommand(const Options& options);
std::string Usage();

} // namespace cgfs
