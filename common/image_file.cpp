#include "common/image_file.h"

#include "common/printable.h"

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <exception>
#include <functional>
#include <memory>
#include <new>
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

namespace {

ImageFormat FormatOf(const std::string& path, const std::string& shown) {
    if (const std::optional<ImageFormat> format = ImageFormatOf(path))
        return *format;
    throw ImageFileError(shown + ": the extension must be .png, .ppm or .svg");
}

} // namespace

ImageFileWriter::ImageFileWriter(const std::string& path, Replace replace)
    : path_(PrintableName(path)), format_(FormatOf(path, path_)),
      file_(path, replace, PrintableName) {}

void ImageFileWriter::WriteText(const std::string& text) {
    if (format_ != ImageFormat::svg)
        throw std::logic_error(path_ + ": text is written only to an .svg");
    file_.Write(reinterpret_cast<const unsigned char*>(text.data()), text.size());
    file_.Sync();
}

void ImageFileWriter::Write(const Canvas& canvas) {
    if (format_ == ImageFormat::svg)
        throw std::logic_error(path_ + ": a canvas is written as .png or .ppm");
    // Rows gather in a buffer of about a megabyte before each write.
    std::string buffer;
    buffer.reserve(1 << 20);
    const auto flush = [&] {
        file_.Write(reinterpret_cast<const unsigned char*>(buffer.data()), buffer.size());
        buffer.clear();
    };
    Encode(format_, canvas, [&](const unsigned char* data, std::size_t size) {
        if (buffer.size() + size > buffer.capacity())
            flush();
        if (size >= buffer.capacity())
            file_.Write(data, size);
        else
            buffer.append(reinterpret_cast<const char*>(data), size);
    });
    flush();
    file_.Sync(); // a finished image must survive a crash
}

void ImageFileWriter::Commit() {
    file_.Commit();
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
