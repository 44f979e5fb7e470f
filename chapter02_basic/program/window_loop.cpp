#include "chapter02_basic/program/window_loop.h"

#include "chapter02_basic/diagrams/diagram_picture.h"
#include "chapter02_basic/program/app.h"
#include "chapter02_basic/program/file_watch.h"
#include "chapter02_basic/program/live.h"
#include "chapter02_basic/program/scene_file.h"
#include "chapter02_basic/square/render_fill.h"
#include "chapter02_basic/square/square_probe.h"
#include "chapter02_basic/variants/probe.h"
#include "chapter02_basic/variants/views.h"
#include "common/image_file.h"
#include "common/printable.h"
#include "common/window.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <new>
#include <optional>
#include <sstream>
#include <thread>

namespace cgfs {

namespace {

// The first chapter02_basic-N.png that is no file at all yet, in the working folder: a
// symlink, even a dangling or looping one, is taken, so a save never writes through one.
std::string NextScreenshotName() {
    for (int n = 1;; ++n) {
        std::string name = "chapter02_basic-" + std::to_string(n) + ".png";
        std::error_code error;
        if (std::filesystem::symlink_status(name, error).type() ==
            std::filesystem::file_type::not_found)
            return name;
    }
}

// The scene file's name, or the built-in scene's, as the strip and the title show it.
std::string SceneName(const Options& options) {
    return options.scene_path
               ? PrintableName(std::filesystem::path(*options.scene_path).filename().string())
               : "Figure 2-10";
}

// The strip's probe, computed off the event loop: each request replaces the one waiting,
// so a burst of mouse motions costs at most one probe more, and the loop never waits for one
// (a probe of a 10,000-sphere scene takes a good part of a second).
class StripProber {
  public:
    struct Request {
        std::shared_ptr<const WrittenScene> scene;
        int Cw, Ch, x, y;
        Variant variant;
    };

    StripProber() : thread_([this] { Loop(); }) {}
    ~StripProber() {
        {
            const std::lock_guard<std::mutex> lock(mutex_);
            stop_ = true;
        }
        wake_.notify_one();
        thread_.join();
    }

    void Ask(Request request) {
        {
            const std::lock_guard<std::mutex> lock(mutex_);
            request_ = std::move(request);
            ++asked_;
        }
        wake_.notify_one();
    }

    // The lines of the newest request's probe, once, when it is done.
    std::optional<std::vector<std::string>> Take() {
        const std::lock_guard<std::mutex> lock(mutex_);
        if (!result_ || result_serial_ != asked_)
            return std::nullopt;
        std::optional<std::vector<std::string>> lines = std::move(result_);
        result_.reset();
        return lines;
    }

    // Whether a probe is asked for and not yet taken.
    bool Waiting() {
        const std::lock_guard<std::mutex> lock(mutex_);
        return request_.has_value() || busy_ || result_.has_value();
    }

  private:
    void Loop() {
        std::unique_lock<std::mutex> lock(mutex_);
        for (;;) {
            wake_.wait(lock, [&] { return stop_ || request_; });
            if (stop_)
                return;
            const Request request = std::move(*request_);
            request_.reset();
            const long serial = asked_;
            busy_ = true;
            lock.unlock();
            std::vector<std::string> lines;
            try {
                lines = StripProbe(Report(*request.scene, request.Cw, request.Ch, request.x,
                                          request.y, request.variant));
            } catch (const std::exception& e) {
                lines = {std::string("probe failed: ") + e.what()};
            }
            lock.lock();
            busy_ = false;
            result_ = std::move(lines);
            result_serial_ = serial;
        }
    }

    std::mutex mutex_;
    std::condition_variable wake_;
    std::optional<Request> request_;
    std::optional<std::vector<std::string>> result_;
    long asked_ = 0, result_serial_ = -1;
    bool stop_ = false, busy_ = false;
    std::thread thread_;
};

class WindowLoop {
  public:
    WindowLoop(const WrittenScene& scene, const Options& options)
        : scene_(std::make_shared<const WrittenScene>(scene)), options_(options),
          variant_(options.variant), view_(options.view), fill_(options.fill),
          window_(WindowTitle(variant_, view_, SceneName(options), std::nullopt), options.Cw,
                  options.Ch),
          canvas_(options.Cw, options.Ch) {
        strip_.scene_name = SceneName(options);
        strip_.rays = static_cast<long>(options.Cw) * options.Ch;
        strip_.shown = false;
        strip_.times = !options.no_times;
        if (options.scene_path)
            watch_.emplace(*options.scene_path);
        if (!window_.Note().empty())
            std::cerr << "chapter02_basic: note: " << window_.Note() << std::endl;
    }
    ~WindowLoop() { StopRender(); }

    int Run();

  private:
    // A render of the state now current: at once when none is in flight, else once the one
    // in flight, cancelled, stops; requests meanwhile coalesce into one render.
    void RequestRender();
    void StartRender();
    void StopRender();
    void FinishRender();
    // Quits within 100 ms: the render is cancelled, and a render or probe that does not stop
    // in time ends with the process.
    int Quit();
    void Reload();
    void ShowStrip();
    // The strip's probe of the pixel under the mouse (or, over the diagram, the clicked one),
    // for the scene and variant now current.
    void ProbeStrip();
    // The render, or with G the diagram of the scene and of the last clicked pixel's ray.
    void ShowPicture();
    void Save();
    void NextDiagram();
    // Shows what a key did, or why it did nothing, in the strip for a few seconds.
    void Notice(const std::string& text) {
        strip_.notice = text;
        notice_until_ = std::chrono::steady_clock::now() + std::chrono::seconds(4);
        ShowStrip();
    }
    ProbeReport ProbeOf(int x, int y) const {
        return Report(*scene_, options_.Cw, options_.Ch, x, y, variant_);
    }
    // The canvas pixel under screen pixel (Sx, Sy), PutPixel's mapping backwards.
    std::optional<std::pair<int, int>> CanvasPixel(int Sx, int Sy) const {
        const int x = CanvasX(options_.Cw, Sx), y = CanvasY(options_.Ch, Sy);
        if (!OnCanvas(options_.Cw, options_.Ch, x, y))
            return std::nullopt;
        return std::pair{x, y};
    }

    // The scene file's doubles and its numbers as written, shared with the render and the probe.
    std::shared_ptr<const WrittenScene> scene_;
    const Options& options_;
    Variant variant_;
    View view_;
    Fill fill_;
    Window window_;
    StripState strip_;
    std::optional<FileWatch> watch_;
    std::optional<std::pair<int, int>> mouse_;
    std::optional<std::pair<int, int>> clicked_; // the pixel whose ray the diagram draws
    std::optional<DiagramPlane> diagram_;        // G: side, top, or the picture (none)

    // The render runs off the event loop, into canvas_, which the loop leaves alone
    // until done_; meanwhile the window keeps showing the previous picture.
    Canvas canvas_;
    std::optional<Canvas> diagram_canvas_; // the event loop's own, made at the first G
    std::thread render_;
    std::atomic<bool> cancel_{false}, done_{false};
    std::atomic<double> progress_{0};
    ViewStats next_stats_;
    Variant next_variant_;
    View next_view_ = View::image;
    Fill next_fill_;
    std::exception_ptr render_error_;
    double render_ms_ = 0; // the render's own time, start to last pixel; read after the join
    bool rendering_ = false, shown_ = false, pending_ = false;
    std::chrono::steady_clock::time_point notice_until_;
    StripProber prober_;
};

void WindowLoop::RequestRender() {
    pending_ = true;
    if (rendering_)
        cancel_ = true;
    else
        StartRender();
}

void WindowLoop::StartRender() {
    StopRender();
    pending_ = false;
    cancel_ = false;
    done_ = false;
    progress_ = 0;
    next_variant_ = variant_;
    next_view_ = view_;
    // A fill is the image's, and the error view's measure when it is not the book's corner.
    next_fill_ = view_ == View::image || view_ == View::error ? fill_ : Fill{};
    render_error_ = nullptr;
    rendering_ = true;
    render_ = std::thread([this, scene = scene_] {
        try {
            RenderControl control;
            control.threads = options_.threads;
            control.progress = [this](double f) { progress_ = f; };
            control.cancel = &cancel_;
            const auto start = std::chrono::steady_clock::now();
            if (next_fill_ == Fill{})
                RenderView(next_view_, next_variant_, *scene, canvas_, &next_stats_, control);
            else if (next_view_ == View::error)
                next_stats_.differing_pixels =
                    RenderFillError(next_fill_, next_variant_, *scene, canvas_, control);
            else
                RenderFill(next_fill_, next_variant_, *scene, canvas_, control);
            render_ms_ =
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                    .count();
        } catch (const RenderCancelled&) {
        } catch (...) {
            render_error_ = std::current_exception();
        }
        done_ = true;
    });
}

// Cancels the render in flight, if any, and waits for its thread.
void WindowLoop::StopRender() {
    if (!render_.joinable())
        return;
    cancel_ = true;
    render_.join();
    rendering_ = false;
}

void WindowLoop::FinishRender() {
    render_.join();
    rendering_ = false;
    if (render_error_)
        std::rethrow_exception(render_error_); // out of memory: the window cannot go on
    if (pending_) { // asked for while this one ran: it shows an older state
        StartRender();
        return;
    }
    // Not the time the loop noticed the end, which waits for its next wake.
    strip_.render_ms = render_ms_;
    strip_.stats = next_stats_;
    strip_.variant = next_variant_;
    strip_.view = next_view_;
    strip_.fill = next_fill_;
    shown_ = true;
    ShowPicture();
    strip_.shown = true;
    window_.SetTitle(WindowTitle(next_variant_, next_view_, strip_.scene_name,
                                 options_.no_times ? std::nullopt : std::optional(strip_.render_ms),
                                 next_fill_));
    std::cout << "rendered " << Name(next_variant_) << " " << Name(next_view_)
              << (next_fill_ == Fill{} ? "" : " --fill " + Name(next_fill_)) << " in "
              << strip_.render_ms << " ms" << std::endl;
}

void WindowLoop::ShowPicture() {
    if (diagram_) {
        const Diagram diagram =
            MakeDiagram(scene_->scene, options_.Cw, options_.Ch, *diagram_, clicked_);
        if (!diagram_canvas_)
            diagram_canvas_.emplace(options_.Cw, options_.Ch);
        DrawDiagram(diagram, *diagram_canvas_);
        strip_.diagram = DiagramLegend(diagram);
        window_.Show(*diagram_canvas_);
        return;
    }
    strip_.diagram.clear();
    if (shown_ && !rendering_)
        window_.Show(canvas_);
    else
        window_.Present();
}

void WindowLoop::NextDiagram() {
    diagram_ = !diagram_                         ? std::optional(DiagramPlane::side)
               : *diagram_ == DiagramPlane::side ? std::optional(DiagramPlane::top)
                                                 : std::nullopt;
    ShowPicture();
    if (!diagram_ && rendering_)
        Notice("G: the picture shows again when its render ends");
    else if (diagram_ && !clicked_)
        Notice("G: click a pixel of the picture first to see its ray");
}

void WindowLoop::Save() {
    // The picture as shown, not the strip; a failed save keeps the window open.
    if (!diagram_ && rendering_) {
        const std::string why = shown_ ? "the picture is being rendered again; S saves once it "
                                         "is shown"
                                       : "nothing to save until the first render ends";
        std::cerr << "chapter02_basic: " << why << std::endl;
        Notice("S: " + why);
        return;
    }
    const std::string name = NextScreenshotName();
    try {
        WriteImage(name, diagram_ ? *diagram_canvas_ : canvas_);
        std::cout << "saved " << name << std::endl;
        Notice("S: saved " + name);
    } catch (const std::exception& e) { // a failed save keeps the window open
        std::cerr << "chapter02_basic: error: " << e.what() << std::endl;
        Notice(std::string("S: not saved: ") + e.what());
    }
}

void WindowLoop::ProbeStrip() {
    const std::optional<std::pair<int, int>> probed = diagram_ ? clicked_ : mouse_;
    if (probed)
        prober_.Ask({scene_, options_.Cw, options_.Ch, probed->first, probed->second, variant_});
    else
        strip_.probe = {"move the mouse over the picture to probe a pixel; click prints --probe"};
}

void WindowLoop::ShowStrip() {
    std::vector<std::string> lines = StripLines(strip_);
    if (rendering_) {
        char line[160];
        std::snprintf(line, sizeof line,
                      "rendering %s, %s: %.0f%% (V, P, F start another; Q quits)",
                      Name(variant_).c_str(), Name(view_).c_str(), 100 * progress_.load());
        lines.insert(lines.begin() + 1, line);
        window_.SetTitle(WindowTitle(variant_, view_, strip_.scene_name, std::nullopt) +
                         " | rendering " + std::to_string(int(100 * progress_.load())) + "%");
    }
    if (window_.SetStatus(lines))
        ShowPicture(); // the strip took room from the canvas, or gave it back
}

// A scene with an error keeps the last good image; the error shows until fixed.
void WindowLoop::Reload() {
    if (!options_.scene_path)
        return;
    try {
        auto next = std::make_shared<const WrittenScene>(LoadWrittenScene(*options_.scene_path));
        if (const auto range_error = CheckRange(variant_, next->scene))
            throw SceneError(PrintableName(*options_.scene_path) + ": error: " + *range_error);
        scene_ = std::move(next);
        strip_.error.clear();
        ProbeStrip(); // the strip reads the new scene at once, not at the next mouse move
        RequestRender();
    } catch (const SceneError& e) {
        strip_.error = e.what();
        std::cerr << e.what() << std::endl;
    }
}

int WindowLoop::Quit() {
    cancel_ = true;
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(80);
    while ((rendering_ && !done_) || prober_.Waiting()) {
        if (std::chrono::steady_clock::now() > until) {
            // Cancel is checked between columns; one column of a heavy view can take longer.
            std::cout.flush();
            std::_Exit(0);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        (void)prober_.Take();
    }
    return 0;
}

int WindowLoop::Run() {
    StartRender();
    ShowStrip();
    auto last_strip = std::chrono::steady_clock::now();
    for (;;) {
        // Woken often while a probe is on its way, so that the strip follows the mouse.
        const WindowEvent event = window_.WaitEvent(prober_.Waiting() ? 5 : 50);
        const bool key = event.kind == WindowEvent::key_press;
        if (event.kind == WindowEvent::quit || (key && event.key == 'q'))
            return Quit();
        if (rendering_ && done_) {
            FinishRender();
            ShowStrip();
        }
        if (std::optional<std::vector<std::string>> probe = prober_.Take()) {
            strip_.probe = std::move(*probe);
            ShowStrip();
        }
        if (key && event.key == 's')
            Save();
        if (key && event.key == 'g')
            NextDiagram();
        if (key && (event.key == 'p' || event.key == 'f' || event.key == 'v')) {
            const Variant next_variant = event.key == 'p'   ? NextPrecision(variant_, scene_->scene)
                                         : event.key == 'f' ? NextQuadratic(variant_)
                                                            : variant_;
            const View next_view = event.key == 'v' ? NextView(view_) : view_;
            if (!(next_variant == variant_) || next_view != view_) {
                variant_ = next_variant;
                view_ = next_view;
                if (CheckFill(fill_, variant_)) {
                    fill_ = Fill{};
                    Notice("P: exact traces no rays through the square: the fill is corner again");
                }
                RequestRender(); // cancels the render in flight, if any
            } else if (event.key == 'f') {
                Notice("F: exact has no formula to switch; P changes the precision");
            } else if (event.key == 'p') {
                Notice("P: no other precision holds this scene's numbers");
            }
        }
        if (key && event.key == 'a') {
            const Fill next = NextFill(fill_, variant_,
                                       options_.fill.kind == FillKind::grid ? options_.fill.n : 4);
            if (view_ != View::image && view_ != View::error)
                Notice("A: a fill is the image's (and the error view's); V back to image shows it");
            if (!(next == fill_)) {
                fill_ = next;
                if (view_ == View::image || view_ == View::error)
                    RequestRender();
            }
        }
        if (key && event.key == 'r') {
            if (options_.scene_path) {
                Reload();
                if (strip_.error.empty())
                    Notice("R: reloaded " + strip_.scene_name);
            } else
                Notice("R: the built-in Figure 2-10 scene has no file to reload");
        }
        if (event.kind == WindowEvent::timeout) {
            const auto now = std::chrono::steady_clock::now();
            if (!strip_.notice.empty() && now > notice_until_) {
                strip_.notice.clear();
                ShowStrip();
            }
            const bool changed = watch_ && watch_->Poll();
            if (changed)
                Reload();
            if (changed || (rendering_ && now - last_strip > std::chrono::milliseconds(200))) {
                ShowStrip();
                last_strip = now;
            }
            continue;
        }
        if (event.kind == WindowEvent::redraw)
            ShowPicture();
        if (event.kind == WindowEvent::resize) {
            if (!diagram_ && !(shown_ && !rendering_))
                window_.ClearCanvas(); // the picture shows, scaled, when its render ends
            ShowPicture();
        }
        // Over the diagram the mouse points at no pixel: the strip keeps the clicked one's.
        if (!diagram_ &&
            (event.kind == WindowEvent::mouse_move || event.kind == WindowEvent::click))
            mouse_ = CanvasPixel(event.Sx, event.Sy);
        if (event.kind == WindowEvent::click && !diagram_ && mouse_) {
            clicked_ = mouse_;
            PrintProbe(std::cout, ProbeOf(mouse_->first, mouse_->second));
            PrintSquareProbe(std::cout, *scene_, options_.Cw, options_.Ch, mouse_->first,
                             mouse_->second, variant_);
            std::cout << std::flush;
        }
        ProbeStrip();
        ShowStrip();
        last_strip = std::chrono::steady_clock::now();
    }
}

} // namespace

int ShowWindow(const WrittenScene& scene, const Options& options) {
    try {
        WindowLoop loop(scene, options);
        return loop.Run();
    } catch (const WindowError& e) { // no display: say how to write the file instead
        std::cerr << "chapter02_basic: error: " << e.what() << ": " << FileCommand(options) << "\n";
    } catch (const std::bad_alloc&) {
        std::cerr << "chapter02_basic: error: " << OutOfMemoryMessage(options.Cw, options.Ch)
                  << "\n";
    } catch (const std::exception& e) { // no display, or a render that failed
        std::cerr << "chapter02_basic: error: " << e.what() << "\n";
    }
    return 1;
}

} // namespace cgfs
