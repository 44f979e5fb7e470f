#pragma once
// The window's live controls, apart from SDL so that tests can check them:
// which variant a key switches to, the title, the strip's lines, and the
// watch on the scene file.

#include "chapter02_basic/scene.h"
#include "chapter02_basic/variants/probe.h"
#include "chapter02_basic/variants/variant.h"
#include "chapter02_basic/variants/views.h"

#include <chrono>
#include <optional>
#include <string>
#include <sys/stat.h>
#include <vector>

namespace cgfs {

// P: the next precision (float, double, long-double, exact, around) whose
// range holds the scene; F: the other formula for the roots.
Variant NextPrecision(const Variant& variant, const Scene& scene);
Variant NextQuadratic(const Variant& variant);

// "Chapter 2: Basic Raytracing | double/book | 5.4 ms": short, so that no
// window manager cuts the variant off.
std::string WindowTitle(const Variant& variant, double render_ms);

// What the strip shows; each entry is one line before wrapping.
struct StripState {
    std::string scene_name; // the file's name, or "Figure 2-10"
    Variant variant;
    View view = View::image;
    ViewStats stats;
    double render_ms = 0;
    long rays = 0;                  // Cw * Ch
    std::vector<std::string> probe; // StripProbe's lines for the pixel under the mouse
    std::string error;              // the last reload's error, if it failed
    bool shown = true;              // false until the first render is on the screen
    std::string notice;             // what the last key did, or why it did nothing
    std::string diagram;            // G: the diagram's legend, in place of the view's
};
std::vector<std::string> StripLines(const StripState& state);

// The pixel's values that the strip shows, from the report --probe prints (so both
// always agree): C, V, the field of view, and for the sphere TraceRay chose a, b, c,
// the discriminant, t1, t2 and the color, or the background.
std::vector<std::string> StripProbe(const ProbeReport& report);

// Watches a file for a change that has settled: rewritten in place, replaced by
// rename, deleted and created again. Poll() says true once per settled change,
// when the file has stayed the same for `settle` and exists.
class FileWatch {
  public:
    using Clock = std::chrono::steady_clock;
    explicit FileWatch(std::string path, Clock::duration settle = std::chrono::milliseconds(100));
    bool Poll(Clock::time_point now = Clock::now());

  private:
    struct Signature {
        bool exists = false;
        dev_t dev = 0;
        ino_t ino = 0;
        off_t size = 0;
        long mtime_s = 0, mtime_ns = 0;
        friend bool operator==(const Signature&, const Signature&) = default;
    };
    Signature Read() const;

    std::string path_;
    Clock::duration settle_;
    Signature loaded_, seen_;
    Clock::time_point seen_at_;
};

} // namespace cgfs
