#pragma once
// An SDL2 window that shows a canvas through one streaming texture.

#include "canvas.h"

#include <memory>
#include <stdexcept>
#include <string>

namespace cgfs {

// What the chapter's program needs to hear from the window.
struct WindowEvent {
    enum Kind { quit, key_press, mouse_move, redraw } kind = redraw;
    char key = 0;       // lowercase letter or digit, for kind == key_press
    int Sx = 0, Sy = 0; // screen pixel under the mouse, for kind == mouse_move
};

class Window {
  public:
    // Throws WindowError when there is no usable display.
    Window(const std::string& title, int width, int height);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    // Uploads the whole canvas into the texture and presents it.
    void Show(const Canvas& canvas);
    void SetTitle(const std::string& title);
    // Blocks until the next event the program cares about.
    WindowEvent WaitEvent();

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

struct WindowError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

} // namespace cgfs
