#include "common/system/file_read.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace cgfs {

std::string ReadRegularFile(const std::string& path, std::size_t limit, long long& size) {
    // O_NONBLOCK so that a FIFO without a writer cannot hang the open.
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0)
        throw FileReadError(FileReadError::Kind::cannot_open, std::strerror(errno));
    struct stat info {};
    if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
        const bool folder = S_ISDIR(info.st_mode);
        ::close(fd);
        throw FileReadError(folder ? FileReadError::Kind::folder : FileReadError::Kind::not_regular,
                            "");
    }
    size = static_cast<long long>(info.st_size);
    std::string text(limit + 1, '\0');
    std::size_t read = 0;
    while (read < text.size()) {
        const ssize_t n = ::read(fd, text.data() + read, text.size() - read);
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0) {
            const int error = errno;
            ::close(fd);
            throw FileReadError(FileReadError::Kind::cannot_read, std::strerror(error));
        }
        if (n == 0)
            break;
        read += static_cast<std::size_t>(n);
    }
    ::close(fd);
    text.resize(read);
    return text;
}

} // namespace cgfs
