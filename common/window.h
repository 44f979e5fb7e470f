#pragma once
// An SDL2 window that shows a canvas at its top-left and a status strip of text lines
// below it (SDL2_ttf, a DejaVu font). The window can be resized: the canvas keeps its
// Cw x Ch and is shown scaled (common/window_layout.h), and the strip always gets the
// height its lines need.

#include "common/canvas.h"

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace cgfs {

// What the chapter's program needs to hear from the window.
struct WindowEvent {
    // redraw: shown again as it was (an expose); resize: the window's size changed.
    enum Kind { quit, key_press, mouse_move, click, redraw, resize, timeout } kind = redraw;
    char key = 0; // lowercase letter or digit, for kind == key_press
    // The canvas's screen pixel under the mouse at any scale, for mouse_move and click;
    // -1, -1 off the canvas.
    int Sx = 0, Sy = 0;
};

class Window {
  public:
    // The strip's least height: a 600 x 600 canvas and its strip fit a 1024 x 768 screen.
    static constexpr int kStripHeight = 140;
    // A canvas narrower than this widens the window, so that the strip stays readable.
    static constexpr int kMinWidth = 600;

    // Opens at the canvas's size plus the strip, reduced to fit the screen. The strip's
    // font is the file $CGFS_FONT names, else the first monospace font of a short list
    // (Debian, Fedora, Arch, Homebrew, macOS); without one the window has no strip, and
    // Note() says why. Throws WindowError when there is no usable display.
    Window(const std::string& title, int Cw, int Ch);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    // Draws the canvas, scaled to the window's layout, and presents it.
    void Show(const Canvas& canvas);
    // Clears the canvas's place (a resize while no picture can be drawn).
    void ClearCanvas();
    // Replaces the strip's text: each line is wrapped at spaces to the window's width. When
    // the lines need more height than the strip has, the window grows (as far as the screen
    // allows) and otherwise the canvas is shown smaller; returns true when the canvas's place
    // changed, so that the caller shows it again.
    bool SetStatus(const std::vector<std::string>& lines);
    void SetTitle(const std::string& title);
    // Why the window has no strip (no font), or empty.
    const std::string& Note() const;
    // Presents what the window already holds (after an expose), without a canvas.
    void Present();
    // Waits at most timeout_ms for the next event the program cares about.
    WindowEvent WaitEvent(int timeout_ms);

  private:
    WindowEvent MouseEvent(WindowEvent::Kind kind, int wx, int wy) const;

    struct Impl;
    std::unique_ptr<Impl> impl_;
};

struct WindowError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

} // namespace cgfs
