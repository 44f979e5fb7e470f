#include "chapter02_basic/program/file_watch.h"

namespace cgfs {

FileWatch::FileWatch(std::string path, Clock::duration settle)
    : path_(std::move(path)), settle_(settle), loaded_(Read()), seen_(loaded_) {}

FileWatch::Signature FileWatch::Read() const {
    struct stat info {};
    if (::stat(path_.c_str(), &info) != 0)
        return {};
#if defined(__APPLE__)
    const struct timespec modified = info.st_mtimespec; // macOS's name for POSIX's st_mtim
#else
    const struct timespec modified = info.st_mtim;
#endif
    return {true,
            info.st_dev,
            info.st_ino,
            info.st_size,
            static_cast<long>(modified.tv_sec),
            static_cast<long>(modified.tv_nsec)};
}

bool FileWatch::Poll(Clock::time_point now) {
    const Signature current = Read();
    if (!(current == seen_)) {
        seen_ = current;
        seen_at_ = now;
        return false;
    }
    if (!current.exists || current == loaded_ || now - seen_at_ < settle_)
        return false;
    loaded_ = current;
    return true;
}

} // namespace cgfs
