#include "chapter02_basic/parallel/render_parallel.h"

#include "chapter02_basic/parallel/work_shares.h"

#include <algorithm>
#include <atomic>
#include <cfenv>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <new>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

namespace cgfs {

void ForEachColumnBand(int Cw, const RenderControl& control,
                       const std::function<void(int worker, Columns band)>& band, int width) {
    width = std::max(1, width);
    const int first = -Cw / 2, bands = (Cw + width - 1) / width;
    ForEachIndex(bands, control, [&](int worker, int i) {
        band(worker, {first + i * width, first + std::min(Cw, (i + 1) * width)});
    });
}

int BandWidth(const Scene& scene, int Ch) {
    // About two million ray-sphere tests a band: some 10 ms in double, 40 in long double.
    const double tests = static_cast<double>(std::max(1, Ch)) *
                         static_cast<double>(std::max<std::size_t>(1, scene.spheres.size()));
    return static_cast<int>(std::clamp(2e6 / tests, 1.0, 32.0));
}

void ForEachColumn(int Cw, const RenderControl& control,
                   const std::function<void(int worker, int x)>& column) {
    ForEachColumnBand(Cw, control, [&](int worker, Columns band) {
        for (int x = band.first; x < band.end; x++) {
            if (control.cancel != nullptr && control.cancel->load())
                throw RenderCancelled();
            column(worker, x);
        }
    });
}

namespace {

// Set when the process exits (as Xlib makes it when the display goes away) with a render
// in flight: the pool's threads stop at their next item instead of finishing the render.
std::atomic<bool> exiting{false};

// Threads kept from one render to the next. A render of a few milliseconds would otherwise
// wait for a new thread to start and for an idle processor to wake; so after each job the
// threads spin for a while (yielding to anything else runnable) before they sleep.
class WorkerPool {
  public:
    ~WorkerPool() {
        exiting = true;
        {
            const std::lock_guard<std::mutex> lock(mutex_);
            stop_ = true;
            ++generation_;
        }
        wake_.notify_all();
        for (std::thread& t : threads_)
            t.join();
    }

    // Held by the caller from before Start until after Wait: one job at a time.
    std::mutex& JobMutex() { return job_mutex_; }

    // Starts threads until there are `wanted` or one cannot start; returns how many there are.
    int Grow(int wanted) {
        const std::lock_guard<std::mutex> lock(mutex_);
        try {
            while (static_cast<int>(threads_.size()) < wanted) {
                const int index = static_cast<int>(threads_.size());
                const std::uint64_t now = generation_.load();
                threads_.emplace_back([this, index, now] { Loop(index, now); });
            }
        } catch (const std::system_error& e) {
            if (shortfall_.empty())
                shortfall_ = e.code().message();
        } catch (const std::bad_alloc&) {
            if (shortfall_.empty())
                shortfall_ = "out of memory";
        }
        return static_cast<int>(threads_.size());
    }

    // Why a thread could not start, the first time one did not; empty while all did.
    std::string Shortfall() {
        const std::lock_guard<std::mutex> lock(mutex_);
        return shortfall_;
    }

    // Runs job(w) for every w in [from, to) on the pool's threads, which Grow has started,
    // and returns at once; Wait() returns when all have returned.
    void Start(int from, int to, const std::function<void(int)>& job) {
        std::unique_lock<std::mutex> lock(mutex_);
        job_ = &job;
        from_ = from, to_ = to;
        remaining_ = static_cast<int>(threads_.size());
        ++generation_;
        lock.unlock();
        wake_.notify_all();
    }

    void Wait() {
        std::unique_lock<std::mutex> lock(mutex_);
        done_.wait(lock, [&] { return remaining_.load() == 0; });
        job_ = nullptr;
    }

    // Whether all have returned, waiting at most `most` for it.
    bool Done(std::chrono::milliseconds most) {
        std::unique_lock<std::mutex> lock(mutex_);
        return done_.wait_for(lock, most, [&] { return remaining_.load() == 0; });
    }

  private:
    static constexpr auto kSpin = std::chrono::milliseconds(20);

    // Thread `index`, which joined the pool at generation `seen`.
    void Loop(int index, std::uint64_t seen) {
        for (;;) {
            const auto until = std::chrono::steady_clock::now() + kSpin;
            while (generation_.load() == seen && std::chrono::steady_clock::now() < until)
                std::this_thread::yield();
            const std::function<void(int)>* job = nullptr;
            int worker = 0;
            {
                std::unique_lock<std::mutex> lock(mutex_);
                wake_.wait(lock, [&] { return generation_.load() != seen; });
                if (stop_)
                    return;
                seen = generation_.load();
                job = job_;
                worker = from_ + index;
                if (worker >= to_)
                    job = nullptr;
            }
            if (job != nullptr)
                (*job)(worker);
            if (--remaining_ == 0) {
                const std::lock_guard<std::mutex> lock(mutex_);
                done_.notify_all();
            }
        }
    }

    std::mutex job_mutex_;
    std::mutex mutex_; // guards what follows but the atomics
    std::condition_variable wake_, done_;
    std::vector<std::thread> threads_;
    std::atomic<std::uint64_t> generation_{0};
    std::atomic<int> remaining_{0};
    const std::function<void(int)>* job_ = nullptr;
    int from_ = 0, to_ = 0;
    bool stop_ = false;
    std::string shortfall_;
};

WorkerPool& Pool() {
    static WorkerPool pool;
    return pool;
}

// Set on the pool's work, so that a render started from inside one runs on its own thread.
thread_local bool in_pool_work = false;

} // namespace

ThreadsStarted StartThreads(int wanted) {
    return {std::min(wanted, Pool().Grow(wanted)), Pool().Shortfall()};
}

void ForEachIndex(int count, const RenderControl& control,
                  const std::function<void(int worker, int i)>& task) {
    const int first = 0, end = std::max(0, count);
    const bool serial =
        ((control.threads <= 1 || end <= 1) && !control.progress) || in_pool_work || end == 0;
    // As many workers as could start; none, and this thread renders alone.
    const int threads =
        serial ? 0 : std::min(std::max(1, control.threads), Pool().Grow(control.threads));
    if (threads == 0) {
        for (int i = first; i < end; ++i) {
            if (control.cancel != nullptr && control.cancel->load())
                throw RenderCancelled();
            task(0, i);
        }
        if (control.progress)
            control.progress(1.0);
        return;
    }
    WorkShares shares(end - first, threads);
    std::atomic<int> done{0};
    std::atomic<bool> failed{false};
    std::exception_ptr error;
    std::mutex error_mutex;
    const auto stop = [&] {
        return failed.load() || exiting.load() ||
               (control.cancel != nullptr && control.cancel->load());
    };
    // The pool's threads round as this one does (ExactFilter::Applies checks this one's).
    const int rounding = std::fegetround();
    const std::function<void(int)> work = [&](int worker) {
        in_pool_work = true;
        const int own_rounding = std::fegetround();
        std::fesetround(rounding);
        try {
            for (int i = shares.Next(worker); i >= 0 && !stop(); i = shares.Next(worker)) {
                task(worker, first + i);
                ++done;
            }
        } catch (...) {
            const std::lock_guard<std::mutex> lock(error_mutex);
            if (!error)
                error = std::current_exception();
            failed = true;
        }
        std::fesetround(own_rounding);
        in_pool_work = false;
    };
    // The pool's threads do the work; this one reports progress or sleeps. (Working here
    // too, it would often share a processor with a pool thread that the system has not
    // yet moved away.)
    {
        const std::lock_guard<std::mutex> one_job(Pool().JobMutex());
        Pool().Start(0, threads, work);
        // Whatever happens here, the workers stop and are waited for before this frame goes.
        struct Waiting {
            ~Waiting() { Pool().Wait(); }
        } waiting;
        try {
            // Woken as soon as the work ends, not at the next report.
            if (control.progress)
                while (!Pool().Done(std::chrono::milliseconds(50)))
                    control.progress(static_cast<double>(done.load()) / (end - first));
        } catch (...) {
            failed = true;
            throw;
        }
    }
    if (error)
        std::rethrow_exception(error);
    if (control.cancel != nullptr && control.cancel->load() && done.load() < end - first)
        throw RenderCancelled();
    if (control.progress)
        control.progress(1.0);
}

} // namespace cgfs
