// chapter02_basic: renders the chapter's scene in a window or to a file.

#include "app.h"
#include "image_file.h"
#include "window.h"

#include <filesystem>
#include <iostream>

using namespace cgfs;

namespace {

const char* const kTitle = "Computer Graphics from Scratch - Chapter 2: Basic Raytracing";

// The first chapter02_basic-N.png that does not exist yet, in the working folder.
std::string NextScreenshotName() {
    for (int n = 1;; ++n) {
        std::string name = "chapter02_basic-" + std::to_string(n) + ".png";
        if (!std::filesystem::exists(name))
            return name;
    }
}

int ShowWindow(const Scene&, const Options&, const Canvas& canvas) {
    try {
        Window window(kTitle, canvas.Cw(), canvas.Ch());
        window.Show(canvas);
        for (;;) {
            const WindowEvent event = window.WaitEvent();
            if (event.kind == WindowEvent::quit ||
                (event.kind == WindowEvent::key_press && event.key == 'q'))
                return 0;
            if (event.kind == WindowEvent::key_press && event.key == 's') {
                const std::string name = NextScreenshotName();
                WriteImage(name, canvas);
                std::cout << "saved " << name << std::endl;
            }
            if (event.kind == WindowEvent::redraw)
                window.Show(canvas);
        }
    } catch (const std::runtime_error& e) {
        std::cerr << "chapter02_basic: error: " << e.what() << "\n";
        return 1;
    }
}

} // namespace

int main(int argc, char** argv) {
    return RunChapter02(std::vector<std::string>(argv + 1, argv + argc), std::cout, std::cerr,
                        ShowWindow);
}
