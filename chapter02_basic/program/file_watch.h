#pragma once
// The window's watch on the scene file: it reloads once an edit has settled.

#include "common/system/file_identity.h"

#include <chrono>
#include <optional>
#include <string>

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
    using Signature = std::optional<FileStamp>; // nothing while the file does not exist

    std::string path_;
    Clock::duration settle_;
    Signature loaded_, seen_;
    Clock::time_point seen_at_;
};

} // namespace cgfs
