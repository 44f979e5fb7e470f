#include "common/system/file_identity.h"

#include <sys/stat.h>

namespace cgfs {

std::optional<FileStamp> StampOf(const std::string& path) {
    struct stat info {};
    if (::stat(path.c_str(), &info) != 0)
        return std::nullopt;
#if defined(__APPLE__)
    const struct timespec modified = info.st_mtimespec; // macOS's name for POSIX's st_mtim
#else
    const struct timespec modified = info.st_mtim;
#endif
    return FileStamp{static_cast<std::uint64_t>(info.st_dev),
                     static_cast<std::uint64_t>(info.st_ino), static_cast<long long>(info.st_size),
                     static_cast<long long>(modified.tv_sec),
                     static_cast<long long>(modified.tv_nsec)};
}

bool SameFile(const std::string& a, const std::string& b) {
    const std::optional<FileStamp> sa = StampOf(a), sb = StampOf(b);
    return sa && sb && sa->device == sb->device && sa->inode == sb->inode;
}

} // namespace cgfs
