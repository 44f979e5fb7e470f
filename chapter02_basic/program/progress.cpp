#include "chapter02_basic/program/progress.h"

#include "common/system/terminal.h"

#include <cstdio>
#include <ostream>

namespace cgfs {

ProgressLine::ProgressLine(std::ostream& out, bool shown, Clock::duration delay)
    : out_(out), shown_(shown), delay_(delay), start_(Clock::now()) {}

bool ProgressLine::StderrIsTerminal() {
    return cgfs::StderrIsTerminal();
}

void ProgressLine::Update(double fraction, Clock::time_point now) {
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    if (!shown_ || now - start_ < delay_ || fraction >= 1)
        return;
    char line[96];
    if (fraction > 0)
        std::snprintf(line, sizeof line, "\rrendering %3.0f%%  %.1f s elapsed, about %.1f s left ",
                      100 * fraction, elapsed, elapsed * (1 - fraction) / fraction);
    else
        std::snprintf(line, sizeof line, "\rrendering   0%%  %.1f s elapsed ", elapsed);
    out_ << line << std::flush;
    drawn_ = true;
}

void ProgressLine::Clear() {
    if (drawn_)
        out_ << "\r\033[K" << std::flush; // back to the line's start, erased
    drawn_ = false;
}

} // namespace cgfs
