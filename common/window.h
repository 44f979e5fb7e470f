#pragma once
// An SDL2 window that shows a canvas at its top-left, exactly Cw x Ch pixels,
// and a status strip of text lines below it (SDL2_ttf, a DejaVu font).

#include "common/canvas.h"

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace cgfs {

// What the chapter's program needs to hear from the window.
struct WindowEvent {
    enum Kind { quit, key_press, mouse_move, click, redraw, timeout } kind = redraw;
    char key = 0;       // lowercase letter or digit, for kind == key_press
    int Sx = 0, Sy = 0; // screen pixel under the mouse, for mouse_move and click
};

class Window {
  public:
    // The strip's fixed height: a 600 x 600 canvas and its strip fit a 1024 x 768 screen.
    static constexpr int kStripHeight = 140;
    // A canvas narrower than this widens the window, so that the strip stays readable.
    static constexpr int kMinWidth = 600;
    // SDL's largest window side: a canvas taller than kMaxSide - kStripHeight gets what is
    // left for its strip, none at kMaxSide.
    static constexpr int kMaxSide = 16384;

    // Throws WindowError when there is no usable display or font.
    Window(const std::string& title, int Cw, int Ch);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    // Copies the canvas into the window's top-left corner and presents it.
    void Show(const Canvas& canvas);
    // Replaces the strip's text: each line is wrapped at spaces to the window's
    // width; lines beyond the strip's height are dropped from the end.
    void SetStatus(const std::vector<std::string>& lines);
    void SetTitle(const std::string& title);
    // Presents what the window already holds (after an expose), without a canvas.
    void Present();
    // Waits at most timeout_ms for the next event the program cares about.
    WindowEvent WaitEvent(int timeout_ms);

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

struct WindowError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

} // namespace cgfs
