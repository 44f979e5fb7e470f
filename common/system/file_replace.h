#pragma once
// A file replaced whole or not at all: written to a hidden temporary beside it, synced,
// then renamed over it.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace cgfs {

// A failure to write or read a file: what() holds the path and the system's reason.
struct FileError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Whether an existing file that the user may not write is replaced: by default it is
// refused, as the shell's `>` refuses it; `any` is --force.
enum class Replace { writable, any };

// The constructor checks the destination (a FIFO, device or folder is refused; a symlink is
// followed to its target; a write-protected file is refused unless `replace` is `any`), opens
// the target's folder once and creates the temporary in it, so that an unwritable folder
// fails before any work. Commit renames the temporary over the target within that folder,
// even if the folder was moved meanwhile. A replaced file's permissions are kept, without
// setuid, setgid or sticky bits, and its owner where the process may set it; a hard link to
// the old file keeps the old contents. Until Commit, the destination is untouched, and the
// destructor removes the temporary. Messages name paths as `printable` writes them.
class ReplacingFile {
  public:
    using Printable = std::string (*)(std::string_view);
    ReplacingFile(const std::string& path, Replace replace, Printable printable);
    ~ReplacingFile();
    ReplacingFile(const ReplacingFile&) = delete;
    ReplacingFile& operator=(const ReplacingFile&) = delete;

    void Write(const unsigned char* data, std::size_t size);
    void Sync(); // what is written survives a crash
    void Commit();

  private:
    void Discard() noexcept;

    std::string shown_, name_, temporary_; // temporary_ and name_ within folder_
    int folder_ = -1, fd_ = -1;
};

// Removes the temporary of the ReplacingFile in flight, if any; safe to call from a signal
// handler (it only calls unlinkat).
void RemoveTemporaryFile() noexcept;

// Flushes an existing file's contents to disk (the benchmark times it apart from writing).
void SyncFile(const std::string& path);

} // namespace cgfs
