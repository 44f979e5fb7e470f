#include "common/window.h"

#include "common/system/terminal.h"
#include "common/window_layout.h"
#include "common/wrap.h"

#include <SDL.h>
#include <SDL_ttf.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <tuple>
#include <vector>

namespace cgfs {

struct Window::Impl {
    SDL_Window* window = nullptr;
    TTF_Font* font = nullptr;
    int Cw = 0, Ch = 0;
    int strip_needed = kStripHeight; // the height the strip's last lines need, 0 without a font
    std::string note;
    bool sdl_initialized = false, ttf_initialized = false;

    // The layout for the window's size now.
    WindowLayout Layout() const {
        int W = 0, H = 0;
        SDL_GetWindowSize(window, &W, &H);
        return LayOut(W, H, Cw, Ch, strip_needed);
    }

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
    return WithStderrSilenced([] { return SDL_Init(SDL_INIT_VIDEO); });
}

// The strip's font: $CGFS_FONT alone when set; else the one found at configure time, then
// where Debian, Fedora, Arch, Homebrew and macOS keep a monospace one.
std::vector<std::string> FontCandidates() {
    if (const char* chosen = std::getenv("CGFS_FONT"); chosen != nullptr && *chosen != '\0')
        return {chosen};
    std::vector<std::string> candidates;
    if (*CGFS_FONT_PATH != '\0')
        candidates.push_back(CGFS_FONT_PATH);
    for (const char* path :
         {"/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf",
          "/usr/share/fonts/dejavu-sans-mono-fonts/DejaVuSansMono.ttf",
          "/usr/share/fonts/TTF/DejaVuSansMono.ttf", "/usr/local/share/fonts/DejaVuSansMono.ttf",
          "/opt/homebrew/share/fonts/DejaVuSansMono.ttf", "/System/Library/Fonts/Menlo.ttc",
          "/System/Library/Fonts/Monaco.ttf"})
        candidates.push_back(path);
    return candidates;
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
    const std::vector<std::string> fonts = FontCandidates();
    for (const std::string& path : fonts)
        if ((impl_->font = TTF_OpenFont(path.c_str(), 13)) != nullptr)
            break;
    if (!impl_->font) {
        impl_->strip_needed = 0;
        impl_->note =
            "no monospace font for the strip (tried " + fonts.front() +
            (fonts.size() > 1 ? " and " + std::to_string(fonts.size() - 1) + " more" : "") +
            "; CGFS_FONT=FILE.ttf names one): the window shows the picture alone";
    }
    impl_->Cw = Cw;
    impl_->Ch = Ch;
    // Larger than the screen, it opens reduced, title and strip on the screen.
    SDL_Rect usable{0, 0, 1 << 14, 1 << 14};
    SDL_GetDisplayUsableBounds(0, &usable);
    const int strip = impl_->strip_needed, min_width = strip > 0 ? kMinWidth : 1;
    auto [width, height] = OpeningSize(Cw, Ch, strip, min_width, usable.w, usable.h);
    if (height < Ch + strip) // reduced: leave room for a window manager's title bar too
        std::tie(width, height) =
            OpeningSize(Cw, Ch, strip, min_width, usable.w, std::max(strip + 1, usable.h - 40));
    impl_->window = SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED,
                                     width, height, SDL_WINDOW_RESIZABLE);
    SDL_Surface* surface = impl_->window ? SDL_GetWindowSurface(impl_->window) : nullptr;
    if (!surface)
        throw WindowError("cannot open a " + std::to_string(width) + "x" + std::to_string(height) +
                          " window: " + SDL_GetError() + advice);
    // Small enough for any screen, large enough for a readable strip.
    if (strip > 0)
        SDL_SetWindowMinimumSize(impl_->window, 320, kStripHeight + 16);
    SDL_FillRect(surface, nullptr, SDL_MapRGB(surface->format, 255, 255, 255));
}

Window::~Window() = default;

namespace {

Uint32 StripColor(const SDL_Surface* surface) {
    return SDL_MapRGB(surface->format, 32, 34, 40);
}

} // namespace

void Window::Show(const Canvas& canvas) {
    SDL_Surface* surface = SDL_GetWindowSurface(impl_->window);
    if (!surface)
        return;
    const WindowLayout layout =
        LayOut(surface->w, surface->h, canvas.Cw(), canvas.Ch(), impl_->strip_needed);
    const Box& c = layout.canvas;
    const int w = std::min(c.w, surface->w), h = std::min(c.h, surface->h);
    SDL_LockSurface(surface);
    auto* pixels = static_cast<unsigned char*>(surface->pixels);
    const unsigned char* rgb = reinterpret_cast<const unsigned char*>(canvas.Pixels().data());
    if (w == canvas.Cw() && h == canvas.Ch()) {
        // Factor 1: the canvas's RGB rows converted in one call, no copy kept.
        SDL_ConvertPixels(w, h, SDL_PIXELFORMAT_RGB24, rgb, canvas.Cw() * 3,
                          surface->format->format, pixels, surface->pitch);
    } else if (w > 0 && h > 0) {
        // Nearest neighbour, window column u showing canvas column floor(u Cw / w), as
        // CanvasPointAt maps a click back; one row of RGB at a time.
        std::vector<unsigned char> row(static_cast<std::size_t>(w) * 3);
        std::vector<int> column(static_cast<std::size_t>(w));
        for (int u = 0; u < w; ++u)
            column[static_cast<std::size_t>(u)] =
                static_cast<int>(static_cast<long long>(u) * canvas.Cw() / c.w);
        for (int v = 0; v < h; ++v) {
            const int Sy = static_cast<int>(static_cast<long long>(v) * canvas.Ch() / c.h);
            const unsigned char* from = rgb + static_cast<std::size_t>(Sy) * canvas.Cw() * 3;
            for (int u = 0; u < w; ++u)
                std::memcpy(
                    &row[static_cast<std::size_t>(u) * 3],
                    from + static_cast<std::size_t>(column[static_cast<std::size_t>(u)]) * 3, 3);
            SDL_ConvertPixels(
                w, 1, SDL_PIXELFORMAT_RGB24, row.data(), w * 3, surface->format->format,
                pixels + static_cast<std::size_t>(v) * surface->pitch, surface->pitch);
        }
    }
    SDL_UnlockSurface(surface);
    // Right of the canvas, the strip's color, so the canvas's edge shows.
    if (surface->w > w) {
        SDL_Rect side{w, 0, surface->w - w, h};
        SDL_FillRect(surface, &side, StripColor(surface));
    }
    impl_->Present();
}

void Window::ClearCanvas() {
    SDL_Surface* surface = SDL_GetWindowSurface(impl_->window);
    if (!surface)
        return;
    const Box c = impl_->Layout().canvas;
    SDL_Rect all{0, 0, surface->w, c.h};
    SDL_FillRect(surface, &all, StripColor(surface));
    impl_->Present();
}

bool Window::SetStatus(const std::vector<std::string>& lines) {
    SDL_Surface* surface = SDL_GetWindowSurface(impl_->window);
    if (!surface || !impl_->font)
        return false;
    const int margin = 6,
              line_height = std::max(TTF_FontLineSkip(impl_->font), TTF_FontHeight(impl_->font));
    // The font is monospace: one glyph's advance gives the characters a line holds.
    int advance = 0;
    if (TTF_GlyphMetrics(impl_->font, 'M', nullptr, nullptr, nullptr, nullptr, &advance) != 0 ||
        advance <= 0)
        advance = 8;
    const std::size_t columns =
        static_cast<std::size_t>(std::max(1, (surface->w - 2 * margin) / advance));
    // Every line, wrapped: the strip grows to hold them all (a text wraps to at most 64).
    std::vector<std::string> rows;
    for (const std::string& text : lines)
        for (std::string& row : WrapText(text, columns, 64))
            rows.push_back(std::move(row));
    const WindowLayout before = impl_->Layout();
    impl_->strip_needed =
        std::max(kStripHeight, 2 * margin + static_cast<int>(rows.size()) * line_height);
    if (before.strip.h < impl_->strip_needed) {
        // Taller, as far as the screen allows, so that the canvas keeps its scale.
        SDL_Rect usable{0, 0, 1 << 14, 1 << 14};
        SDL_GetDisplayUsableBounds(0, &usable);
        const int H = std::min(usable.h, before.canvas.h + impl_->strip_needed);
        if (H > surface->h) {
            SDL_SetWindowSize(impl_->window, surface->w, H);
            surface = SDL_GetWindowSurface(impl_->window);
            if (!surface)
                return false;
        }
    }
    const WindowLayout layout = impl_->Layout();
    const Box& strip = layout.strip;
    SDL_Rect area{strip.x, strip.y, strip.w, strip.h};
    SDL_FillRect(surface, &area, StripColor(surface));
    int y = strip.y + margin;
    for (const std::string& row : rows) {
        if (y + line_height > strip.y + strip.h)
            break; // only in a window too small for its strip at all
        SDL_Surface* rendered =
            TTF_RenderUTF8_Blended(impl_->font, row.c_str(), SDL_Color{230, 230, 230, 255});
        if (rendered) {
            SDL_Rect at{margin, y, rendered->w, rendered->h};
            SDL_BlitSurface(rendered, nullptr, surface, &at);
            SDL_FreeSurface(rendered);
        }
        y += line_height;
    }
    impl_->Present();
    return !(layout.canvas == before.canvas);
}

const std::string& Window::Note() const {
    return impl_->note;
}

void Window::Present() {
    impl_->Present();
}

void Window::SetTitle(const std::string& title) {
    SDL_SetWindowTitle(impl_->window, title.c_str());
}

WindowEvent Window::MouseEvent(WindowEvent::Kind kind, int wx, int wy) const {
    const auto point = CanvasPointAt(impl_->Layout(), impl_->Cw, impl_->Ch, wx, wy);
    return {kind, 0, point ? point->first : -1, point ? point->second : -1};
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
            return MouseEvent(WindowEvent::mouse_move, x, y);
        }
        case SDL_MOUSEBUTTONDOWN:
            if (e.button.button == SDL_BUTTON_LEFT)
                return MouseEvent(WindowEvent::click, e.button.x, e.button.y);
            break;
        case SDL_WINDOWEVENT:
            if (e.window.event == SDL_WINDOWEVENT_SIZE_CHANGED)
                return {WindowEvent::resize};
            if (e.window.event == SDL_WINDOWEVENT_EXPOSED)
                return {WindowEvent::redraw};
            break;
        default:
            break;
        }
    }
}

} // namespace cgfs
