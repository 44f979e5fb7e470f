#pragma once
// How a render runs: on how many threads, who hears of its progress, and the
// flag that cancels it.

#include <atomic>
#include <functional>
#include <stdexcept>

namespace cgfs {

struct RenderControl {
    int threads = 1;
    // Called on the rendering thread now and then with the fraction done, 0 to 1.
    std::function<void(double)> progress;
    // When it becomes true the render stops early and throws RenderCancelled.
    const std::atomic<bool>* cancel = nullptr;

    bool Plain() const { return threads <= 1 && !progress && cancel == nullptr; }

    // The same control for pass `pass` (from 0) of `passes`: its progress maps into that
    // pass's share of the whole, so that a render of several passes counts up once.
    RenderControl Pass(int pass, int passes) const {
        RenderControl part = *this;
        if (progress)
            part.progress = [whole = progress, pass, passes](double f) {
                whole((pass + f) / passes);
            };
        return part;
    }
};

struct RenderCancelled : std::runtime_error {
    RenderCancelled() : std::runtime_error("render cancelled") {}
};

} // namespace cgfs
