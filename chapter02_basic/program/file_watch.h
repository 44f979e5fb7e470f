#pragma once
// The window's watch on the scene file: it reloads once an edit has settled.

#include <chrono>
#include <string>
#include <sys/stat.h>

namespace cgfs {

// Watches a file for a change that has settled: rewritten in place, replaced by
// rename, deleted and created again. Poll() says true once per settled change,
// when the file has stayed the same for `settle` and exists.
class FileWatch {
  public:
    using Clock = std::chrono::steady_clock;
    explicit FileWatch(std::string path, Clock::duration settle = std::chrono::milliseconds(100));
    bool Poll(Clock::time_point now = Clock::now());

  private:
    struct Signature {
        bool exists = false;
        dev_t dev = 0;
        ino_t ino = 0;
        off_t size = 0;
        long mtime_s = 0, mtime_ns = 0;
        friend bool operator==(const Signature&, const Signature&) = default;
    };
    Signature Read() const;

    std::string path_;
    Clock::duration settle_;
    Signature loaded_, seen_;
    Clock::time_point seen_at_;
};

} // namespace cgfs
