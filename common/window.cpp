#include "common/window.h"

#include "common/wrap.h"

#include <SDL.h>
#include <SDL_ttf.h>

#include <algorithm>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

namespace cgfs {

struct Window::Impl {
    SDL_Window* window = nullptr;
    TTF_Font* font = nullptr;
    int Cw = 0, Ch = 0, width = 0, height = 0, strip = 0;
    bool sdl_initialized = false, ttf_initialized = false;

    ~Impl() {
        if (font)
            TTF_CloseFont(font);
        if (ttf_initialized)
            TTF_Quit();
        if (window)
            SDL_DestroyWindow(window);
        if (sdl_initialized)
            SDL_Quit();
    }
    void Present() { SDL_UpdateWindowSurface(window); }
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

Window::Window(const std::string& title, int Cw, int Ch) : impl_(std::make_unique<Impl>()) {
    const std::string advice = "; use -o FILE.png to write the image instead";
    // The program's own SIGINT and SIGTERM handlers quit at once, even mid-render.
    SDL_SetHint(SDL_HINT_NO_SIGNAL_HANDLERS, "1");
    // The window's own X11 framebuffer, not a GL texture behind it: one copy of the
    // pixels beside the canvas, however large.
    SDL_SetHint(SDL_HINT_FRAMEBUFFER_ACCELERATION, "0");
    if (QuietSDLInit() != 0)
        throw WindowError(std::string("no display (") + SDL_GetError() + ")" + advice);
    impl_->sdl_initialized = true;
    const char* driver = SDL_GetCurrentVideoDriver();
    if (IsHeadlessDriver(driver))
        throw WindowError(std::string("no display (SDL video driver '") +
                          (driver ? driver : "none") + "')" + advice);
    if (TTF_Init() != 0)
        throw WindowError(std::string("cannot start SDL_ttf: ") + TTF_GetError());
    impl_->ttf_initialized = true;
    impl_->font = TTF_OpenFont(CGFS_FONT_PATH, 13);
    if (!impl_->font)
        throw WindowError(std::string("cannot open the font " CGFS_FONT_PATH ": ") +
                          TTF_GetError());
    impl_->Cw = Cw;
    impl_->Ch = Ch;
    impl_->width = std::max(Cw, kMinWidth);
    impl_->strip = std::max(0, std::min(kStripHeight, kMaxSide - Ch));
    impl_->height = Ch + impl_->strip;
    impl_->window = SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED,
                                     impl_->width, impl_->height, 0);
    SDL_Surface* surface = impl_->window ? SDL_GetWindowSurface(impl_->window) : nullptr;
    if (!surface)
        throw WindowError("cannot open a " + std::to_string(impl_->width) + "x" +
                          std::to_string(impl_->height) + " window: " + SDL_GetError() + advice);
    SDL_FillRect(surface, nullptr, SDL_MapRGB(surface->format, 255, 255, 255));
}

Window::~Window() = default;

void Window::Show(const Canvas& canvas) {
    SDL_Surface* surface = SDL_GetWindowSurface(impl_->window);
    if (!surface)
        return;
    // The canvas's bytes are RGB rows from the top: converted in one call, no copy kept.
    const int w = std::min(canvas.Cw(), surface->w), h = std::min(canvas.Ch(), surface->h);
    SDL_LockSurface(surface);
    SDL_ConvertPixels(w, h, SDL_PIXELFORMAT_RGB24, canvas.Pixels().data(), canvas.Cw() * 3,
                      surface->format->format, surface->pixels, surface->pitch);
    SDL_UnlockSurface(surface);
    impl_->Present();
}

void Window::SetStatus(const std::vector<std::string>& lines) {
    SDL_Surface* surface = SDL_GetWindowSurface(impl_->window);
    if (!surface)
        return;
    SDL_Rect strip{0, impl_->Ch, impl_->width, impl_->strip};
    SDL_FillRect(surface, &strip, SDL_MapRGB(surface->format, 32, 34, 40));
    // Right of a narrow canvas, the strip's color too, so the canvas's edge shows.
    if (impl_->width > impl_->Cw) {
        SDL_Rect side{impl_->Cw, 0, impl_->width - impl_->Cw, impl_->Ch};
        SDL_FillRect(surface, &side, SDL_MapRGB(surface->format, 32, 34, 40));
    }
    const int margin = 6, line_height = TTF_FontLineSkip(impl_->font);
    // The font is monospace: one glyph's advance gives the characters a line holds.
    int advance = 0;
    if (TTF_GlyphMetrics(impl_->font, 'M', nullptr, nullptr, nullptr, nullptr, &advance) != 0 ||
        advance <= 0)
        advance = 8;
    const std::size_t columns =
        static_cast<std::size_t>(std::max(1, (impl_->width - 2 * margin) / advance));
    int y = impl_->Ch + margin;
    for (const std::string& text : lines) {
        const int room = (impl_->Ch + impl_->strip - y) / line_height;
        if (room <= 0)
            break;
        for (const std::string& line : WrapText(text, columns, static_cast<std::size_t>(room))) {
            SDL_Surface* rendered =
                TTF_RenderUTF8_Blended(impl_->font, line.c_str(), SDL_Color{230, 230, 230, 255});
            if (rendered) {
                SDL_Rect at{margin, y, rendered->w, rendered->h};
                SDL_BlitSurface(rendered, nullptr, surface, &at);
                SDL_FreeSurface(rendered);
            }
            y += line_height;
        }
    }
    impl_->Present();
}

void Window::Present() {
    impl_->Present();
}

void Window::SetTitle(const std::string& title) {
    SDL_SetWindowTitle(impl_->window, title.c_str());
}

WindowEvent Window::WaitEvent(int timeout_ms) {
    // Polled, not SDL_WaitEventTimeout: that one wakes itself by sending an X event to a
    // window a window manager may just have closed (BadWindow, and Xlib exits).
    const Uint64 until = SDL_GetTicks64() + static_cast<Uint64>(timeout_ms);
    SDL_Event e;
    for (;;) {
        if (!SDL_PollEvent(&e)) {
            if (SDL_GetTicks64() >= until)
                return {WindowEvent::timeout};
            SDL_Delay(2);
            continue;
        }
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
            // Only where the mouse is now: a burst of motions is one event, so that a slow
            // probe runs once for it, not once for each.
            int x = e.motion.x, y = e.motion.y;
            SDL_Event later;
            while (SDL_PeepEvents(&later, 1, SDL_GETEVENT, SDL_MOUSEMOTION, SDL_MOUSEMOTION) == 1)
                x = later.motion.x, y = later.motion.y;
            return {WindowEvent::mouse_move, 0, x, y};
        }
        case SDL_MOUSEBUTTONDOWN:
            if (e.button.button == SDL_BUTTON_LEFT)
                return {WindowEvent::click, 0, e.button.x, e.button.y};
            break;
        case SDL_WINDOWEVENT:
            if (e.window.event == SDL_WINDOWEVENT_EXPOSED ||
                e.window.event == SDL_WINDOWEVENT_SIZE_CHANGED)
                return {WindowEvent::redraw};
            break;
        default:
            break;
        }
    }
}

} // namespace cgfs
