#include "image_file.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <memory>
#include <sys/stat.h>
#include <unistd.h>

namespace cgfs {

namespace {

std::string Lowercase(std::string s) {
    for (char& c : s)
        if (c >= 'A' && c <= 'Z')
            c = static_cast<char>(c - 'A' + 'a');
    return s;
}

std::string Reason(int error) {
    return std::strerror(error);
}

std::string RGBBytes(const Canvas& canvas) {
    std::string bytes;
    bytes.reserve(canvas.Pixels().size() * 3);
    for (Color c : canvas.Pixels()) {
        bytes.push_back(static_cast<char>(c.r));
        bytes.push_back(static_cast<char>(c.g));
        bytes.push_back(static_cast<char>(c.b));
    }
    return bytes;
}

void AppendToString(void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                               static_cast<std::size_t>(size));
}

void WriteAll(int fd, const std::string& bytes, const std::string& path) {
    std::size_t done = 0;
    while (done < bytes.size()) {
        ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0)
            throw ImageFileError(path + ": " + Reason(errno));
        done += static_cast<std::size_t>(n);
    }
}

} // namespace

std::optional<ImageFormat> ImageFormatOf(const std::string& path) {
    const std::string lower = Lowercase(path);
    auto endsWith = [&](const char* ext) {
        const std::size_t n = std::strlen(ext);
        return lower.size() > n && lower.compare(lower.size() - n, n, ext) == 0;
    };
    if (endsWith(".png"))
        return ImageFormat::png;
    if (endsWith(".ppm"))
        return ImageFormat::ppm;
    return std::nullopt;
}

std::string EncodeImage(ImageFormat format, const Canvas& canvas) {
    const std::string rgb = RGBBytes(canvas);
    if (format == ImageFormat::ppm)
        return "P6\n" + std::to_string(canvas.Cw()) + " " + std::to_string(canvas.Ch()) +
               "\n255\n" + rgb;
    std::string png;
    if (!stbi_write_png_to_func(AppendToString, &png, canvas.Cw(), canvas.Ch(), 3, rgb.data(),
                                canvas.Cw() * 3))
        throw ImageFileError("PNG encoding failed");
    return png;
}

void WriteImage(const std::string& path, const Canvas& canvas) {
    const std::optional<ImageFormat> format = ImageFormatOf(path);
    if (!format)
        throw ImageFileError(path + ": the extension must be .png or .ppm");
    const std::string bytes = EncodeImage(*format, canvas);

    std::string temporary = path + ".tmp-XXXXXX";
    const int fd = ::mkstemp(temporary.data());
    if (fd < 0)
        throw ImageFileError(path + ": " + Reason(errno));
    bool closed = false;
    try {
        WriteAll(fd, bytes, path);
        // mkstemp creates the file 0600; give it the permissions a new file gets.
        const mode_t mask = ::umask(0);
        ::umask(mask);
        ::fchmod(fd, 0666 & ~mask);
        if (::fsync(fd) != 0)
            throw ImageFileError(path + ": " + Reason(errno));
        closed = true;
        if (::close(fd) != 0)
            throw ImageFileError(path + ": " + Reason(errno));
    } catch (...) {
        if (!closed)
            ::close(fd);
        ::unlink(temporary.c_str());
        throw;
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
        const int error = errno;
        ::unlink(temporary.c_str());
        throw ImageFileError(path + ": " + Reason(error));
    }
}

Canvas ReadPNG(const std::string& path) {
    int w = 0, h = 0, channels = 0;
    std::unique_ptr<unsigned char, void (*)(void*)> data(
        stbi_load(path.c_str(), &w, &h, &channels, 3), stbi_image_free);
    if (!data)
        throw ImageFileError(path + ": " + stbi_failure_reason());
    Canvas canvas(w, h);
    for (int Sy = 0; Sy < h; ++Sy)
        for (int Sx = 0; Sx < w; ++Sx) {
            const unsigned char* p = data.get() + (static_cast<std::size_t>(Sy) * w + Sx) * 3;
            canvas.PutPixel(CanvasX(w, Sx), CanvasY(h, Sy), Color{p[0], p[1], p[2]});
        }
    return canvas;
}

} // namespace cgfs
