#include "common/system/terminal.h"

#include <fcntl.h>
#include <unistd.h>

namespace cgfs {

bool StderrIsTerminal() {
    return ::isatty(STDERR_FILENO) == 1;
}

int WithStderrSilenced(const std::function<int()>& call) {
    const int saved = ::dup(STDERR_FILENO);
    const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (saved >= 0 && null >= 0)
        ::dup2(null, STDERR_FILENO);
    const int status = call();
    if (saved >= 0 && null >= 0)
        ::dup2(saved, STDERR_FILENO);
    if (null >= 0)
        ::close(null);
    if (saved >= 0)
        ::close(saved);
    return status;
}

} // namespace cgfs
