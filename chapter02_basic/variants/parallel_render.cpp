#include "parallel_render.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <mutex>
#include <new>
#include <system_error>
#include <thread>
#include <vector>

namespace cgfs {

void ForEachColumn(int Cw, const RenderControl& control,
                   const std::function<void(int worker, int x)>& column) {
    const int first = -Cw / 2;
    ForEachIndex(Cw, control, [&](int worker, int i) { column(worker, first + i); });
}

void ForEachIndex(int count, const RenderControl& control,
                  const std::function<void(int worker, int i)>& task) {
    const int first = 0, end = count;
    if (control.threads <= 1 && !control.progress) {
        for (int i = first; i < end; ++i) {
            if (control.cancel != nullptr && control.cancel->load())
                throw RenderCancelled();
            task(0, i);
        }
        return;
    }
    std::atomic<int> next{first}, done{0};
    std::atomic<bool> failed{false};
    std::exception_ptr error;
    std::mutex error_mutex;
    const auto stop = [&] {
        return failed.load() || (control.cancel != nullptr && control.cancel->load());
    };
    const auto work = [&](int worker) {
        try {
            for (int i = next++; i < end && !stop(); i = next++) {
                task(worker, i);
                ++done;
            }
        } catch (...) {
            const std::lock_guard<std::mutex> lock(error_mutex);
            if (!error)
                error = std::current_exception();
            failed = true;
        }
    };
    const int threads = std::max(1, control.threads);
    std::vector<std::thread> workers;
    try {
        for (int w = 0; w < threads; ++w)
            workers.emplace_back(work, w);
    } catch (const std::system_error&) {
        failed = true; // no thread: the machine is out of resources, reported as memory
        for (std::thread& t : workers)
            t.join();
        throw std::bad_alloc();
    }
    // This thread reports progress while the workers render.
    const auto joined = [&] {
        for (std::thread& t : workers)
            t.join();
    };
    if (control.progress) {
        while (done.load() < end - first && !stop()) {
            control.progress(static_cast<double>(done.load()) / (end - first));
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
    }
    joined();
    if (error)
        std::rethrow_exception(error);
    if (control.cancel != nullptr && control.cancel->load() && done.load() < end - first)
        throw RenderCancelled();
    if (control.progress)
        control.progress(1.0);
}

} // namespace cgfs
