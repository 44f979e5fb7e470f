#pragma once
// Telling files apart, and telling when one changed.

#include <cstdint>
#include <optional>
#include <string>

namespace cgfs {

// What changes when a file is rewritten in place or replaced by rename.
struct FileStamp {
    std::uint64_t device = 0, inode = 0;
    long long size = 0, modified_s = 0, modified_ns = 0;
    friend bool operator==(const FileStamp&, const FileStamp&) = default;
};

// The stamp of the file at `path` (symlinks followed), or nothing if there is none.
std::optional<FileStamp> StampOf(const std::string& path);

// Whether two paths name the same file, through another name or a link.
bool SameFile(const std::string& a, const std::string& b);

} // namespace cgfs
