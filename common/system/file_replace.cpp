#include "common/system/file_replace.h"

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstring>
#include <fcntl.h>
#include <random>
#include <sys/stat.h>
#include <unistd.h>

namespace cgfs {

namespace {

std::string Reason(int error) {
    return std::strerror(error);
}

// The temporary a signal handler removes, relative to its folder: a fixed buffer, no
// allocation there.
char g_temporary[32];
std::atomic<int> g_temporary_folder{-1};

std::string FolderOf(const std::string& path) {
    const std::size_t slash = path.rfind('/');
    if (slash == std::string::npos)
        return ".";
    return slash == 0 ? "/" : path.substr(0, slash);
}

std::string NameOf(const std::string& path) {
    const std::size_t slash = path.rfind('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

// Whether this user may write the existing file `name`: the system's answer, and for root,
// to whom the system says yes, a write bit set (as rm calls a file without one
// "write-protected").
bool MayWrite(int folder, const std::string& name, const struct stat& info) {
    if (::faccessat(folder, name.c_str(), W_OK, AT_EACCESS) != 0)
        return false;
    return ::geteuid() != 0 || (info.st_mode & 0222) != 0;
}

// A hidden name of the short fixed length g_temporary holds, not yet taken in `folder`.
int CreateTemporary(int folder, std::string& name) {
    static std::atomic<unsigned> counter{0};
    std::random_device seed;
    for (int attempt = 0; attempt < 100; ++attempt) {
        const unsigned long long bits = (static_cast<unsigned long long>(seed()) << 20) ^
                                        (counter++ * 2654435761u) ^
                                        static_cast<unsigned long long>(::getpid());
        char text[7];
        for (int k = 0; k < 6; ++k)
            text[k] = "abcdefghijklmnopqrstuvwxyz0123456789"[(bits >> (5 * k)) % 36];
        text[6] = '\0';
        name = std::string(".cgfs-") + text;
        const int fd = ::openat(folder, name.c_str(),
                                O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
        if (fd >= 0 || errno != EEXIST)
            return fd;
    }
    errno = EEXIST;
    return -1;
}

// The file that writing `path` replaces: symlinks followed to their final target,
// which need not exist yet.
std::string FinalTarget(const std::string& path, const std::string& shown) {
    std::string p = path;
    for (int hops = 0; hops < 40; ++hops) {
        struct stat info {};
        if (::lstat(p.c_str(), &info) != 0 || !S_ISLNK(info.st_mode))
            return p;
        std::string link(PATH_MAX, '\0');
        const ssize_t n = ::readlink(p.c_str(), link.data(), link.size());
        if (n < 0)
            throw FileError(shown + ": " + Reason(errno));
        link.resize(static_cast<std::size_t>(n));
        p = link[0] == '/' ? link : FolderOf(p) + "/" + link;
    }
    throw FileError(shown + ": " + Reason(ELOOP));
}

const char* KindOf(mode_t mode) {
    if (S_ISDIR(mode))
        return "a folder";
    if (S_ISFIFO(mode))
        return "a FIFO";
    if (S_ISCHR(mode) || S_ISBLK(mode))
        return "a device";
    if (S_ISSOCK(mode))
        return "a socket";
    return "not a regular file";
}

} // namespace

ReplacingFile::ReplacingFile(const std::string& path, Replace replace, Printable printable)
    : shown_(printable(path)) {
    const std::string target = FinalTarget(path, shown_);
    const std::string folder = FolderOf(target);
    name_ = NameOf(target);
    const auto folder_error = [&](const char* what, int error) {
        return FileError(shown_ + ": cannot " + what + " the folder '" + printable(folder) +
                         "': " + Reason(error));
    };
    // Opened once: the temporary is made, renamed and removed relative to it.
#ifdef O_PATH
    folder_ = ::open(folder.c_str(), O_PATH | O_DIRECTORY | O_CLOEXEC); // needs no read right
#else
    folder_ = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
#endif
    if (folder_ < 0)
        throw folder_error("open", errno);
    // A new file gets the permissions the umask allows; a replaced one keeps its own.
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode_t mode = 0666 & ~mask;
    struct stat info {};
    const bool replacing = ::fstatat(folder_, name_.c_str(), &info, AT_SYMLINK_NOFOLLOW) == 0;
    if (replacing) {
        const auto refuse = [&](const std::string& why) {
            Discard();
            return FileError(shown_ + ": " + why + "; it is left as it is");
        };
        if (!S_ISREG(info.st_mode))
            throw refuse("is " + std::string(KindOf(info.st_mode)) + ", not a regular file");
        if (replace == Replace::writable && !MayWrite(folder_, name_, info))
            throw refuse("the file is write-protected (--force replaces it)");
        mode = info.st_mode & 0777;
    }
    fd_ = CreateTemporary(folder_, temporary_);
    if (fd_ < 0) {
        const int error = errno;
        temporary_.clear();
        Discard();
        throw error == ENAMETOOLONG ? FileError(shown_ + ": " + Reason(error))
                                    : folder_error("create a file in", error);
    }
    std::memcpy(g_temporary, temporary_.c_str(), temporary_.size() + 1);
    g_temporary_folder = folder_;
    // The owner where the process may set it (root may; others at most their own groups).
    if (replacing && (info.st_uid != ::geteuid() || info.st_gid != ::getegid()))
        if (::fchown(fd_, info.st_uid, info.st_gid) != 0)
            (void)::fchown(fd_, static_cast<uid_t>(-1), info.st_gid);
    if (::fchmod(fd_, mode) != 0) {
        const int error = errno;
        Discard();
        throw FileError(shown_ + ": " + Reason(error));
    }
}

ReplacingFile::~ReplacingFile() {
    Discard();
}

void ReplacingFile::Discard() noexcept {
    if (fd_ >= 0)
        ::close(fd_);
    fd_ = -1;
    if (!temporary_.empty()) {
        g_temporary_folder = -1;
        ::unlinkat(folder_, temporary_.c_str(), 0);
        temporary_.clear();
    }
    if (folder_ >= 0)
        ::close(folder_);
    folder_ = -1;
}

void ReplacingFile::Write(const unsigned char* data, std::size_t size) {
    std::size_t done = 0;
    while (done < size) {
        const ssize_t n = ::write(fd_, data + done, size - done);
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0)
            throw FileError(shown_ + ": " + Reason(errno));
        done += static_cast<std::size_t>(n);
    }
}

void ReplacingFile::Sync() {
    if (::fsync(fd_) != 0)
        throw FileError(shown_ + ": " + Reason(errno));
}

void ReplacingFile::Commit() {
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0)
        throw FileError(shown_ + ": " + Reason(errno));
    if (::renameat(folder_, temporary_.c_str(), folder_, name_.c_str()) != 0)
        throw FileError(shown_ + ": " + Reason(errno));
    g_temporary_folder = -1;
    temporary_.clear();
    Discard();
}

void RemoveTemporaryFile() noexcept {
    if (const int folder = g_temporary_folder.load(); folder >= 0)
        ::unlinkat(folder, g_temporary, 0);
}

void SyncFile(const std::string& path) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0)
        throw FileError(path + ": " + Reason(errno));
    const int status = ::fsync(fd), error = errno;
    ::close(fd);
    if (status != 0)
        throw FileError(path + ": " + Reason(error));
}

} // namespace cgfs
