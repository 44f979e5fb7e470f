#pragma once
// Writing a canvas as PNG or binary PPM, chosen by the file's extension, and
// reading a PNG back (for tests and the accuracy study).

#include "canvas.h"

#include <optional>
#include <stdexcept>
#include <string>

namespace cgfs {

enum class ImageFormat { png, ppm };

// By extension, case-insensitively: .png or .ppm; nothing for anything else.
std::optional<ImageFormat> ImageFormatOf(const std::string& path);

// A failure to write or read: what() holds the path and the system's reason.
struct ImageFileError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Writes to a temporary file in the same folder and renames it over `path`
// only when complete, so a failure never leaves a half-written file.
void WriteImage(const std::string& path, const Canvas& canvas);

// Encoded bytes, without touching the file system.
std::string EncodeImage(ImageFormat format, const Canvas& canvas);

Canvas ReadPNG(const std::string& path);

} // namespace cgfs
