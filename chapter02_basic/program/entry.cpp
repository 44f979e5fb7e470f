// The program around the listings: the command line, then the window loop
// (keys, mouse probe) or the image file.

#include "program/entry.h"

#include "image_file.h"
#include "program/app.h"
#include "program/live.h"
#include "variants/probe.h"
#include "variants/variant.h"
#include "window.h"

#include <csignal>
#include <filesystem>
#include <iostream>
#include <new>
#include <optional>
#include <unistd.h>

using namespace cgfs;

namespace {

// The first chapter02_basic-N.png that does not exist yet, in the working folder.
std::string NextScreenshotName() {
    for (int n = 1;; ++n) {
        std::string name = "chapter02_basic-" + std::to_string(n) + ".png";
        if (!std::filesystem::exists(name))
            return name;
    }
}

// SIGINT, SIGTERM, SIGHUP: no half-written temporary is left, whatever is running.
extern "C" void QuitOnSignal(int signal) {
    RemoveTemporaryImageFile();
    ::_exit(128 + signal);
}

void InstallSignalHandlers() {
    struct sigaction action {};
    action.sa_handler = QuitOnSignal;
    sigemptyset(&action.sa_mask);
    for (int signal : {SIGINT, SIGTERM, SIGHUP})
        ::sigaction(signal, &action, nullptr);
    // A file-size limit then fails the write with EFBIG, reported like any write error.
    ::signal(SIGXFSZ, SIG_IGN);
}

int ShowWindow(const Scene& scene, const Options& options) {
    try {
        Variant variant = options.variant;
        std::optional<std::pair<int, int>> mouse; // canvas coordinates under the mouse
        std::string under_mouse;
        // The display is checked before the render, which may be long.
        Window window(WindowTitle(variant, 0, under_mouse), options.Cw, options.Ch);
        Canvas canvas(options.Cw, options.Ch);
        double render_ms = TimedRender(variant, scene, canvas);
        window.SetTitle(WindowTitle(variant, render_ms, under_mouse));
        window.Show(canvas);
        for (;;) {
            const WindowEvent event = window.WaitEvent();
            const bool key = event.kind == WindowEvent::key_press;
            if (event.kind == WindowEvent::quit || (key && event.key == 'q'))
                return 0;
            if (key && event.key == 's') {
                // A failed save is reported, and the window stays open.
                const std::string name = NextScreenshotName();
                try {
                    WriteImage(name, canvas);
                    std::cout << "saved " << name << std::endl;
                } catch (const ImageFileError& e) {
                    std::cerr << "chapter02_basic: error: " << e.what() << std::endl;
                }
            }
            if (key && (event.key == 'p' || event.key == 'f')) {
                const Variant next =
                    event.key == 'p' ? NextPrecision(variant, scene) : NextQuadratic(variant);
                if (!(next == variant)) {
                    variant = next;
                    render_ms = TimedRender(variant, scene, canvas);
                    window.Show(canvas);
                    std::cout << "rendered " << Name(variant) << " in " << render_ms << " ms"
                              << std::endl;
                }
            }
            if (event.kind == WindowEvent::redraw)
                window.Show(canvas);
            if (event.kind == WindowEvent::mouse_move) {
                const int x = CanvasX(canvas.Cw(), event.Sx);
                const int y = CanvasY(canvas.Ch(), event.Sy);
                mouse = OnCanvas(canvas.Cw(), canvas.Ch(), x, y) ? std::optional(std::pair{x, y})
                                                                 : std::nullopt;
            }
            under_mouse = mouse ? ProbeSummary(Probe(scene, canvas.Cw(), canvas.Ch(), mouse->first,
                                                     mouse->second, variant),
                                               variant)
                                : "";
            window.SetTitle(WindowTitle(variant, render_ms, under_mouse));
        }
    } catch (const std::runtime_error& e) {
        std::cerr << "chapter02_basic: error: " << e.what() << "\n";
    } catch (const std::bad_alloc&) {
        std::cerr << "chapter02_basic: error: " << OutOfMemoryMessage(options.Cw, options.Ch)
                  << "\n";
    }
    return 1;
}

} // namespace

int cgfs::Chapter02Main(int argc, char** argv) {
    InstallSignalHandlers();
    return RunChapter02(std::vector<std::string>(argv + 1, argv + argc), std::cout, std::cerr,
                        ShowWindow);
}
