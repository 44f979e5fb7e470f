#pragma once
// Writing a canvas as PNG or binary PPM, chosen by the file's extension, and
// reading a PNG back (for tests and the accuracy study).

#include "common/canvas.h"
#include "common/system/file_replace.h"

#include <optional>
#include <string>

namespace cgfs {

enum class ImageFormat { png, ppm, svg };

// By extension, case-insensitively: .png, .ppm or .svg; nothing for anything else.
std::optional<ImageFormat> ImageFormatOf(const std::string& path);

// A failure to write or read an image file.
using ImageFileError = FileError;

// An image file on its way to `path`, by ReplacingFile (common/system/file_replace.h): the
// destination is checked and the temporary created before any rendering, Write streams the
// rows and syncs them to disk, and Commit puts the image in place; until then the
// destination is untouched.
class ImageFileWriter {
  public:
    explicit ImageFileWriter(const std::string& path, Replace replace = Replace::writable);

    void Write(const Canvas& canvas);        // a .png or .ppm
    void WriteText(const std::string& text); // a .svg
    void Commit();

  private:
    std::string path_; // as messages print it
    ImageFormat format_;
    ReplacingFile file_;
};

// ImageFileWriter's three steps at once.
void WriteImage(const std::string& path, const Canvas& canvas, Replace replace = Replace::writable);
void WriteVectorImage(const std::string& path, const std::string& svg,
                      Replace replace = Replace::writable);

// Encoded bytes, without touching the file system.
std::string EncodeImage(ImageFormat format, const Canvas& canvas);

Canvas ReadPNG(const std::string& path);

} // namespace cgfs
