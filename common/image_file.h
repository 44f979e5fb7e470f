#pragma once
// Writing a canvas as PNG or binary PPM, chosen by the file's extension, and
// reading a PNG back (for tests and the accuracy study).

#include "common/canvas.h"

#include <optional>
#include <stdexcept>
#include <string>

namespace cgfs {

enum class ImageFormat { png, ppm, svg };

// By extension, case-insensitively: .png, .ppm or .svg; nothing for anything else.
std::optional<ImageFormat> ImageFormatOf(const std::string& path);

// A failure to write or read: what() holds the path and the system's reason.
struct ImageFileError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Whether an existing file that the user may not write is replaced: by default it is
// refused, as the shell's `>` refuses it; `any` is --force.
enum class Replace { writable, any };

// An image file on its way to `path`. The constructor checks the destination (a FIFO,
// device or folder is refused; a symlink is followed to its target; a write-protected file
// is refused unless `replace` is `any`), opens the target's folder once and creates a hidden
// temporary in it, so that an unwritable folder fails before any rendering. Write streams the
// rows and syncs them to disk; Commit renames the temporary over the target within that
// folder, even if the folder was moved meanwhile. A replaced file's permissions are kept,
// without setuid, setgid or sticky bits, and its owner where the process may set it; a hard
// link to the old file keeps the old image. Until Commit, the destination is untouched, and
// the destructor removes the temporary.
class ImageFileWriter {
  public:
    explicit ImageFileWriter(const std::string& path, Replace replace = Replace::writable);
    ~ImageFileWriter();
    ImageFileWriter(const ImageFileWriter&) = delete;
    ImageFileWriter& operator=(const ImageFileWriter&) = delete;

    void Write(const Canvas& canvas);        // a .png or .ppm
    void WriteText(const std::string& text); // a .svg
    void Commit();

  private:
    void Discard() noexcept;

    std::string path_, name_, temporary_; // temporary_ and name_ within folder_
    ImageFormat format_;
    int folder_ = -1, fd_ = -1;
};

// ImageFileWriter's three steps at once.
void WriteImage(const std::string& path, const Canvas& canvas, Replace replace = Replace::writable);
void WriteVectorImage(const std::string& path, const std::string& svg,
                      Replace replace = Replace::writable);

// Removes the temporary of the ImageFileWriter in flight, if any; safe to call
// from a signal handler (it only calls unlink).
void RemoveTemporaryImageFile() noexcept;

// Encoded bytes, without touching the file system.
std::string EncodeImage(ImageFormat format, const Canvas& canvas);

Canvas ReadPNG(const std::string& path);

} // namespace cgfs
