#include "common/image_file.h"

#include "common/printable.h"

#include <png.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fcntl.h>
#include <functional>
#include <memory>
#include <new>
#include <random>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace cgfs {

namespace {

static_assert(sizeof(Color) == 3, "a canvas row is its RGB bytes, written as they are");

// Where encoded bytes go: a file descriptor or a string.
using Sink = std::function<void(const unsigned char*, std::size_t)>;

std::string Lowercase(std::string s) {
    for (char& c : s)
        if (c >= 'A' && c <= 'Z')
            c = static_cast<char>(c - 'A' + 'a');
    return s;
}

std::string Reason(int error) {
    return std::strerror(error);
}

const unsigned char* Row(const Canvas& canvas, int Sy) {
    return reinterpret_cast<const unsigned char*>(canvas.Pixels().data() +
                                                  static_cast<std::size_t>(Sy) *
                                                      static_cast<std::size_t>(canvas.Cw()));
}

void EncodePPM(const Canvas& canvas, const Sink& sink) {
    const std::string header =
        "P6\n" + std::to_string(canvas.Cw()) + " " + std::to_string(canvas.Ch()) + "\n255\n";
    sink(reinterpret_cast<const unsigned char*>(header.data()), header.size());
    for (int Sy = 0; Sy < canvas.Ch(); ++Sy)
        sink(Row(canvas, Sy), static_cast<std::size_t>(canvas.Cw()) * 3);
}

// libpng reports errors by longjmp; the sink's exception waits here meanwhile.
struct PngContext {
    const Sink* sink;
    std::exception_ptr error;
    std::string message;
};

void PngWrite(png_structp png, png_bytep data, png_size_t size) {
    auto* context = static_cast<PngContext*>(png_get_io_ptr(png));
    try {
        (*context->sink)(data, size);
    } catch (...) {
        context->error = std::current_exception();
    }
    if (context->error)
        png_error(png, "write failed");
}

void PngFlush(png_structp) {}

[[noreturn]] void PngFail(png_structp png, png_const_charp message) {
    static_cast<PngContext*>(png_get_error_ptr(png))->message = message;
    png_longjmp(png, 1);
}

void PngWarn(png_structp, png_const_charp) {}

// Row by row, so that only one row of encoder state exists beside the canvas.
void EncodePNG(const Canvas& canvas, const Sink& sink) {
    PngContext context{&sink, nullptr, ""};
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &context, PngFail, PngWarn);
    if (png == nullptr)
        throw std::bad_alloc();
    png_infop info = png_create_info_struct(png);
    if (info == nullptr) {
        png_destroy_write_struct(&png, nullptr);
        throw std::bad_alloc();
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        if (context.error)
            std::rethrow_exception(context.error);
        if (context.message.find("emory") != std::string::npos)
            throw std::bad_alloc();
        throw ImageFileError("PNG encoding failed: " + context.message);
    }
    png_set_write_fn(png, &context, PngWrite, PngFlush);
    png_set_IHDR(png, info, static_cast<png_uint_32>(canvas.Cw()),
                 static_cast<png_uint_32>(canvas.Ch()), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    // A low level: flat-colored renders compress well anyway, and big ones encode fast.
    png_set_compression_level(png, 3);
    png_write_info(png, info);
    for (int Sy = 0; Sy < canvas.Ch(); ++Sy)
        png_write_row(png, Row(canvas, Sy));
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
}

void Encode(ImageFormat format, const Canvas& canvas, const Sink& sink) {
    if (format == ImageFormat::svg)
        throw std::logic_error("a canvas is encoded as PNG or PPM, not SVG");
    if (format == ImageFormat::ppm)
        EncodePPM(canvas, sink);
    else
        EncodePNG(canvas, sink);
}

void WriteAll(int fd, const unsigned char* data, std::size_t size, const std::string& path) {
    std::size_t done = 0;
    while (done < size) {
        const ssize_t n = ::write(fd, data + done, size - done);
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0)
            throw ImageFileError(path + ": " + Reason(errno));
        done += static_cast<std::size_t>(n);
    }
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
            throw ImageFileError(shown + ": " + Reason(errno));
        link.resize(static_cast<std::size_t>(n));
        p = link[0] == '/' ? link : FolderOf(p) + "/" + link;
    }
    throw ImageFileError(shown + ": " + Reason(ELOOP));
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

std::optional<ImageFormat> ImageFormatOf(const std::string& path) {
    const std::string lower = Lowercase(path);
    auto endsWith = [&](const char* ext) {
        const std::size_t n = std::strlen(ext);
        return lower.size() > n && lower.compare(lower.size() - n, n, ext) == 0 &&
               lower[lower.size() - n - 1] != '/';
    };
    if (endsWith(".png"))
        return ImageFormat::png;
    if (endsWith(".ppm"))
        return ImageFormat::ppm;
    if (endsWith(".svg"))
        return ImageFormat::svg;
    return std::nullopt;
}

ImageFileWriter::ImageFileWriter(const std::string& path, Replace replace)
    : path_(PrintableName(path)) {
    const std::optional<ImageFormat> format = ImageFormatOf(path);
    if (!format)
        throw ImageFileError(path_ + ": the extension must be .png, .ppm or .svg");
    format_ = *format;
    const std::string target = FinalTarget(path, path_);
    const std::string folder = FolderOf(target);
    name_ = NameOf(target);
    const auto folder_error = [&](const char* what, int error) {
        return ImageFileError(path_ + ": cannot " + what + " the folder '" + PrintableName(folder) +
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
            return ImageFileError(path_ + ": " + why + "; it is left as it is");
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
        throw error == ENAMETOOLONG ? ImageFileError(path_ + ": " + Reason(error))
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
        throw ImageFileError(path_ + ": " + Reason(error));
    }
}

ImageFileWriter::~ImageFileWriter() {
    Discard();
}

void ImageFileWriter::Discard() noexcept {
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

void ImageFileWriter::WriteText(const std::string& text) {
    if (format_ != ImageFormat::svg)
        throw std::logic_error(path_ + ": text is written only to an .svg");
    WriteAll(fd_, reinterpret_cast<const unsigned char*>(text.data()), text.size(), path_);
    if (::fsync(fd_) != 0)
        throw ImageFileError(path_ + ": " + Reason(errno));
}

void ImageFileWriter::Write(const Canvas& canvas) {
    if (format_ == ImageFormat::svg)
        throw std::logic_error(path_ + ": a canvas is written as .png or .ppm");
    // Rows gather in a buffer of about a megabyte before each write.
    std::string buffer;
    buffer.reserve(1 << 20);
    const auto flush = [&] {
        WriteAll(fd_, reinterpret_cast<const unsigned char*>(buffer.data()), buffer.size(), path_);
        buffer.clear();
    };
    Encode(format_, canvas, [&](const unsigned char* data, std::size_t size) {
        if (buffer.size() + size > buffer.capacity())
            flush();
        if (size >= buffer.capacity())
            WriteAll(fd_, data, size, path_);
        else
            buffer.append(reinterpret_cast<const char*>(data), size);
    });
    flush();
    // A finished image must survive a crash.
    if (::fsync(fd_) != 0)
        throw ImageFileError(path_ + ": " + Reason(errno));
}

void ImageFileWriter::Commit() {
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0)
        throw ImageFileError(path_ + ": " + Reason(errno));
    if (::renameat(folder_, temporary_.c_str(), folder_, name_.c_str()) != 0)
        throw ImageFileError(path_ + ": " + Reason(errno));
    g_temporary_folder = -1;
    temporary_.clear();
    Discard();
}

void WriteImage(const std::string& path, const Canvas& canvas, Replace replace) {
    ImageFileWriter writer(path, replace);
    writer.Write(canvas);
    writer.Commit();
}

void WriteVectorImage(const std::string& path, const std::string& svg, Replace replace) {
    ImageFileWriter writer(path, replace);
    writer.WriteText(svg);
    writer.Commit();
}

void RemoveTemporaryImageFile() noexcept {
    if (const int folder = g_temporary_folder.load(); folder >= 0)
        ::unlinkat(folder, g_temporary, 0);
}

std::string EncodeImage(ImageFormat format, const Canvas& canvas) {
    std::string bytes;
    Encode(format, canvas, [&](const unsigned char* data, std::size_t size) {
        bytes.append(reinterpret_cast<const char*>(data), size);
    });
    return bytes;
}

Canvas ReadPNG(const std::string& path) {
    // libpng's simplified reader, converting any PNG to 8-bit RGB.
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    const auto failed = [&] {
        const std::string why = image.message;
        png_image_free(&image);
        return ImageFileError(PrintableName(path) + ": " + why);
    };
    if (!png_image_begin_read_from_file(&image, path.c_str()))
        throw failed();
    image.format = PNG_FORMAT_RGB;
    if (image.width > 1 << 16 || image.height > 1 << 16) {
        png_image_free(&image);
        throw ImageFileError(PrintableName(path) + ": " + std::to_string(image.width) + "x" +
                             std::to_string(image.height) + " is larger than a canvas can be");
    }
    const int w = static_cast<int>(image.width), h = static_cast<int>(image.height);
    std::vector<unsigned char> rgb(PNG_IMAGE_SIZE(image));
    if (!png_image_finish_read(&image, nullptr, rgb.data(), 0, nullptr))
        throw failed();
    Canvas canvas(w, h);
    for (int Sy = 0; Sy < h; ++Sy)
        for (int Sx = 0; Sx < w; ++Sx) {
            const unsigned char* p = rgb.data() + (static_cast<std::size_t>(Sy) * w + Sx) * 3;
            canvas.PutPixel(CanvasX(w, Sx), CanvasY(h, Sy), Color{p[0], p[1], p[2]});
        }
    return canvas;
}

} // namespace cgfs
