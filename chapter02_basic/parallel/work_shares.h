#pragma once
// Indices shared out among workers, each keeping to a contiguous run.

#include "chapter02_basic/parallel/cache_aligned.h"

#include <atomic>
#include <cstdint>
#include <vector>

namespace cgfs {

// ForEachIndex's schedule: the indices [0, count) cut into one contiguous share per worker,
// which takes its own from the front and then helps the others from the back of the share with
// the most left. So neighbouring bands of the canvas are written by one core, one after another.
// Handed out one at a time, neighbours went to both cores, and two threads of RenderExactFast
// ran no faster than one (docs/fast_exact.md, "Threads").
class WorkShares {
  public:
    WorkShares(int count, int workers) : shares_(static_cast<std::size_t>(workers)) {
        for (int w = 0; w < workers; ++w)
            shares_[static_cast<std::size_t>(w)].range =
                Pack(static_cast<std::uint32_t>(std::int64_t{count} * w / workers),
                     static_cast<std::uint32_t>(std::int64_t{count} * (w + 1) / workers));
    }

    // The next index for `worker`, or -1 when none is left anywhere.
    int Next(int worker) {
        if (const int i = TakeFront(shares_[static_cast<std::size_t>(worker)]); i >= 0)
            return i;
        for (;;) {
            Share* fullest = nullptr;
            std::uint32_t most = 0;
            for (Share& share : shares_) {
                const std::uint64_t r = share.range.load();
                if (Back(r) > Front(r) && Back(r) - Front(r) > most)
                    fullest = &share, most = Back(r) - Front(r);
            }
            if (fullest == nullptr)
                return -1;
            if (const int i = TakeBack(*fullest); i >= 0)
                return i;
        }
    }

  private:
    struct alignas(kCacheLine) Share {
        std::atomic<std::uint64_t> range{0}; // [front, back): front in the high half
    };
    static std::uint64_t Pack(std::uint32_t front, std::uint32_t back) {
        return std::uint64_t{front} << 32 | back;
    }
    static std::uint32_t Front(std::uint64_t r) { return static_cast<std::uint32_t>(r >> 32); }
    static std::uint32_t Back(std::uint64_t r) { return static_cast<std::uint32_t>(r); }

    static int TakeFront(Share& share) {
        std::uint64_t r = share.range.load();
        while (Front(r) < Back(r))
            if (share.range.compare_exchange_weak(r, Pack(Front(r) + 1, Back(r))))
                return static_cast<int>(Front(r));
        return -1;
    }
    static int TakeBack(Share& share) {
        std::uint64_t r = share.range.load();
        while (Front(r) < Back(r))
            if (share.range.compare_exchange_weak(r, Pack(Front(r), Back(r) - 1)))
                return static_cast<int>(Back(r) - 1);
        return -1;
    }

    std::vector<Share> shares_;
};

} // namespace cgfs
