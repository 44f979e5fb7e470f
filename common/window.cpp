#include "window.h"

#include <SDL.h>

#include <cstring>
#include <fcntl.h>
#include <unistd.h>

namespace cgfs {

struct Window::Impl {
    SDL_Window* window = nullptr;
    SDL_Renderer* renderer = nullptr;
    SDL_Texture* texture = nullptr;
    int width = 0, height = 0;
    bool sdl_initialized = false;

    ~Impl() {
        if (texture)
            SDL_DestroyTexture(texture);
        if (renderer)
            SDL_DestroyRenderer(renderer);
        if (window)
            SDL_DestroyWindow(window);
        if (sdl_initialized)
            SDL_Quit();
    }
};

namespace {

// SDL falls back to these when there is no real display; nothing would be seen.
bool IsHeadlessDriver(const char* driver) {
    return driver == nullptr || std::strcmp(driver, "offscreen") == 0 ||
           std::strcmp(driver, "dummy") == 0 || std::strcmp(driver, "evdev") == 0;
}

// SDL_Init with stderr silenced: probing drivers that are not there (Wayland
// without XDG_RUNTIME_DIR, say) makes their libraries print; SDL_GetError tells.
int QuietSDLInit() {
    const int saved = ::dup(2);
    const int null = ::open("/dev/null", O_WRONLY);
    if (saved >= 0 && null >= 0)
        ::dup2(null, 2);
    const int status = SDL_Init(SDL_INIT_VIDEO);
    if (saved >= 0 && null >= 0)
        ::dup2(saved, 2);
    if (null >= 0)
        ::close(null);
    if (saved >= 0)
        ::close(saved);
    return status;
}

} // namespace

Window::Window(const std::string& title, int width, int height) : impl_(std::make_unique<Impl>()) {
    const std::string advice = "; use -o FILE.png to write the image instead";
    // The program's own SIGINT and SIGTERM handlers quit at once, even mid-render.
    SDL_SetHint(SDL_HINT_NO_SIGNAL_HANDLERS, "1");
    if (QuietSDLInit() != 0)
        throw WindowError(std::string("no display (") + SDL_GetError() + ")" + advice);
    impl_->sdl_initialized = true;
    const char* driver = SDL_GetCurrentVideoDriver();
    if (IsHeadlessDriver(driver))
        throw WindowError(std::string("no display (SDL video driver '") +
                          (driver ? driver : "none") + "')" + advice);
    impl_->width = width;
    impl_->height = height;
    impl_->window = SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED,
                                     width, height, 0);
    if (impl_->window)
        impl_->renderer = SDL_CreateRenderer(impl_->window, -1, 0);
    if (impl_->renderer)
        impl_->texture = SDL_CreateTexture(impl_->renderer, SDL_PIXELFORMAT_RGB24,
                                           SDL_TEXTUREACCESS_STREAMING, width, height);
    if (!impl_->texture) {
        throw WindowError("cannot open a " + std::to_string(width) + "x" + std::to_string(height) +
                          " window: " + SDL_GetError() + advice);
    }
}

Window::~Window() = default;

void Window::Show(const Canvas& canvas) {
    void* pixels = nullptr;
    int pitch = 0;
    if (SDL_LockTexture(impl_->texture, nullptr, &pixels, &pitch) == 0) {
        for (int Sy = 0; Sy < canvas.Ch(); ++Sy) {
            auto* row =
                static_cast<unsigned char*>(pixels) + static_cast<std::ptrdiff_t>(Sy) * pitch;
            for (int Sx = 0; Sx < canvas.Cw(); ++Sx) {
                const Color c = canvas.At(Sx, Sy);
                row[3 * Sx + 0] = c.r;
                row[3 * Sx + 1] = c.g;
                row[3 * Sx + 2] = c.b;
            }
        }
        SDL_UnlockTexture(impl_->texture);
    }
    SDL_RenderClear(impl_->renderer);
    SDL_RenderCopy(impl_->renderer, impl_->texture, nullptr, nullptr);
    SDL_RenderPresent(impl_->renderer);
}

void Window::SetTitle(const std::string& title) {
    SDL_SetWindowTitle(impl_->window, title.c_str());
}

WindowEvent Window::WaitEvent() {
    SDL_Event e;
    while (SDL_WaitEvent(&e)) {
        switch (e.type) {
        case SDL_QUIT:
            return {WindowEvent::quit};
        case SDL_KEYDOWN: {
            const SDL_Keycode k = e.key.keysym.sym;
            if (k == SDLK_ESCAPE)
                return {WindowEvent::quit};
            if ((k >= SDLK_a && k <= SDLK_z) || (k >= SDLK_0 && k <= SDLK_9))
                return {WindowEvent::key_press, static_cast<char>(k)};
            break;
        }
        case SDL_MOUSEMOTION: {
            // Window and canvas can differ in size when a window manager resizes it.
            int w = 0, h = 0;
            SDL_GetWindowSize(impl_->window, &w, &h);
            WindowEvent m{WindowEvent::mouse_move};
            m.Sx =
                w > 0 ? static_cast<int>(static_cast<long long>(e.motion.x) * impl_->width / w) : 0;
            m.Sy = h > 0 ? static_cast<int>(static_cast<long long>(e.motion.y) * impl_->height / h)
                         : 0;
            return m;
        }
        case SDL_WINDOWEVENT:
            if (e.window.event == SDL_WINDOWEVENT_EXPOSED ||
                e.window.event == SDL_WINDOWEVENT_SIZE_CHANGED)
                return {WindowEvent::redraw};
            break;
        default:
            break;
        }
    }
    return {WindowEvent::quit};
}

} // namespace cgfs
