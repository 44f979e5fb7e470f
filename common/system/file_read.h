#pragma once
// Reading a small text file whole, refusing what is not a regular file.

#include <cstddef>
#include <stdexcept>
#include <string>

namespace cgfs {

// Why a file could not be read; what() is the system's reason, where it gave one.
struct FileReadError : std::runtime_error {
    enum class Kind { cannot_open, folder, not_regular, cannot_read };
    FileReadError(Kind k, const std::string& reason) : std::runtime_error(reason), kind(k) {}
    Kind kind;
};

// The file's bytes, at most `limit` + 1 of them (one past the limit says it is too large).
// A folder, FIFO or device is refused without blocking; `size` gets the file's size.
std::string ReadRegularFile(const std::string& path, std::size_t limit, long long& size);

} // namespace cgfs
