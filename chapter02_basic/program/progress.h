#pragma once
// One progress line on a terminal for a render that takes more than about a
// second: percent, elapsed, estimated remaining, redrawn in place and cleared
// at the end; nothing at all when the stream is not a terminal.

#include <chrono>
#include <iosfwd>

namespace cgfs {

class ProgressLine {
  public:
    using Clock = std::chrono::steady_clock;
    // `shown`: whether `out` is a terminal (ForTerminal() tells for stderr).
    ProgressLine(std::ostream& out, bool shown, Clock::duration delay = std::chrono::seconds(1));
    ~ProgressLine() { Clear(); }
    ProgressLine(const ProgressLine&) = delete;
    ProgressLine& operator=(const ProgressLine&) = delete;

    void Update(double fraction, Clock::time_point now = Clock::now());
    void Clear();

    static bool StderrIsTerminal();

  private:
    std::ostream& out_;
    bool shown_, drawn_ = false;
    Clock::duration delay_;
    Clock::time_point start_;
};

} // namespace cgfs
