#include "window_loop.h"

#include "image_file.h"
#include "printable.h"
#include "program/app.h"
#include "program/live.h"
#include "program/scene_file.h"
#include "variants/probe.h"
#include "variants/views.h"
#include "window.h"

#include <chrono>
#include <filesystem>
#include <iostream>
#include <new>
#include <optional>
#include <sstream>

namespace cgfs {

namespace {

// The first chapter02_basic-N.png that does not exist yet, in the working folder.
std::string NextScreenshotName() {
    for (int n = 1;; ++n) {
        std::string name = "chapter02_basic-" + std::to_string(n) + ".png";
        if (!std::filesystem::exists(name))
            return name;
    }
}

class WindowLoop {
  public:
    WindowLoop(const Scene& scene, const Options& options)
        : scene_(scene), options_(options), variant_(options.variant), view_(options.view),
          window_(WindowTitle(variant_, 0), options.Cw, options.Ch),
          canvas_(options.Cw, options.Ch) {
        strip_.scene_name =
            options.scene_path
                ? PrintableName(std::filesystem::path(*options.scene_path).filename().string())
                : "Figure 2-10";
        strip_.rays = static_cast<long>(options.Cw) * options.Ch;
        if (options.scene_path)
            watch_.emplace(*options.scene_path);
    }

    int Run();

  private:
    void Render();
    void Reload();
    void ShowStrip() { window_.SetStatus(StripLines(strip_)); }
    std::string ProbeText(int x, int y) const {
        std::ostringstream text;
        PrintProbe(text, scene_, options_.Cw, options_.Ch, x, y, variant_);
        return text.str();
    }
    // The canvas pixel under screen pixel (Sx, Sy), PutPixel's mapping backwards.
    std::optional<std::pair<int, int>> CanvasPixel(int Sx, int Sy) const {
        const int x = CanvasX(options_.Cw, Sx), y = CanvasY(options_.Ch, Sy);
        if (!OnCanvas(options_.Cw, options_.Ch, x, y))
            return std::nullopt;
        return std::pair{x, y};
    }

    Scene scene_;
    const Options& options_;
    Variant variant_;
    View view_;
    Window window_;
    Canvas canvas_;
    StripState strip_;
    std::optional<FileWatch> watch_;
    std::optional<std::pair<int, int>> mouse_;
};

void WindowLoop::Render() {
    const auto start = std::chrono::steady_clock::now();
    RenderView(view_, variant_, scene_, canvas_, &strip_.stats);
    strip_.render_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    strip_.variant = variant_;
    strip_.view = view_;
    window_.Show(canvas_);
    window_.SetTitle(WindowTitle(variant_, strip_.render_ms));
    std::cout << "rendered " << Name(variant_) << " " << Name(view_) << " in " << strip_.render_ms
              << " ms" << std::endl;
}

// A scene with an error keeps the last good image; the error shows until fixed.
void WindowLoop::Reload() {
    if (!options_.scene_path)
        return;
    try {
        Scene next = LoadSceneFile(*options_.scene_path);
        if (const auto range_error = CheckRange(variant_, next))
            throw SceneError(PrintableName(*options_.scene_path) + ": error: " + *range_error);
        scene_ = std::move(next);
        strip_.error.clear();
        Render();
    } catch (const SceneError& e) {
        strip_.error = e.what();
        std::cerr << e.what() << std::endl;
    }
}

int WindowLoop::Run() {
    Render();
    ShowStrip();
    for (;;) {
        const WindowEvent event = window_.WaitEvent(50);
        const bool key = event.kind == WindowEvent::key_press;
        if (event.kind == WindowEvent::quit || (key && event.key == 'q'))
            return 0;
        if (key && event.key == 's') {
            // The view as shown, not the strip; a failed save keeps the window open.
            const std::string name = NextScreenshotName();
            try {
                WriteImage(name, canvas_);
                std::cout << "saved " << name << std::endl;
            } catch (const ImageFileError& e) {
                std::cerr << "chapter02_basic: error: " << e.what() << std::endl;
            }
        }
        if (key && (event.key == 'p' || event.key == 'f' || event.key == 'v')) {
            const Variant next_variant = event.key == 'p'   ? NextPrecision(variant_, scene_)
                                         : event.key == 'f' ? NextQuadratic(variant_)
                                                            : variant_;
            const View next_view = event.key == 'v' ? NextView(view_) : view_;
            if (!(next_variant == variant_) || next_view != view_) {
                variant_ = next_variant;
                view_ = next_view;
                Render();
            }
        }
        if (key && event.key == 'r')
            Reload();
        if (event.kind == WindowEvent::timeout) {
            if (watch_ && watch_->Poll()) {
                Reload();
                ShowStrip();
            }
            continue;
        }
        if (event.kind == WindowEvent::redraw)
            window_.Show(canvas_);
        if (event.kind == WindowEvent::mouse_move || event.kind == WindowEvent::click)
            mouse_ = CanvasPixel(event.Sx, event.Sy);
        if (event.kind == WindowEvent::click && mouse_)
            std::cout << ProbeText(mouse_->first, mouse_->second) << std::flush;
        strip_.probe = mouse_ ? StripProbe(ProbeText(mouse_->first, mouse_->second))
                              : std::vector<std::string>{"move the mouse over the picture to "
                                                         "probe a pixel; click prints --probe"};
        ShowStrip();
    }
}

} // namespace

int ShowWindow(const Scene& scene, const Options& options) {
    try {
        WindowLoop loop(scene, options);
        return loop.Run();
    } catch (const std::runtime_error& e) {
        std::cerr << "chapter02_basic: error: " << e.what() << "\n";
    } catch (const std::bad_alloc&) {
        std::cerr << "chapter02_basic: error: " << OutOfMemoryMessage(options.Cw, options.Ch)
                  << "\n";
    }
    return 1;
}

} // namespace cgfs
