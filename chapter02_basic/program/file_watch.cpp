#include "chapter02_basic/program/file_watch.h"

namespace cgfs {

FileWatch::FileWatch(std::string path, Clock::duration settle)
    : path_(std::move(path)), settle_(settle), loaded_(StampOf(path_)), seen_(loaded_) {}

bool FileWatch::Poll(Clock::time_point now) {
    const Signature current = StampOf(path_);
    if (!(current == seen_)) {
        seen_ = current;
        seen_at_ = now;
        return false;
    }
    if (!current || current == loaded_ || now - seen_at_ < settle_)
        return false;
    loaded_ = current;
    return true;
}

} // namespace cgfs
