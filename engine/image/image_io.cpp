#include "image/image_io.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <stdexcept>

#include <spng.h>

#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image.h>
#include <stb_image_write.h>

#include "image/png_encoder.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace obscura {

namespace {

void checkPixelCount(const Rgba8Image& image, const std::string& what) {
    if (image.pixels.size() != size_t(image.width) * image.height * 4)
        throw std::runtime_error("writePng: " + what + ": pixel count does not match the size");
}

} // namespace

std::vector<uint8_t> encodePng(const Rgba8Image& image, const std::string& what) {
    checkPixelCount(image, what);
    PngRowEncoder encoder(image.width, image.height, what);
    encoder.writeRows(image.pixels.data(), image.height);
    return encoder.takeBytes();
}

void writePng(const std::filesystem::path& file, const Rgba8Image& image, const PngText& text) {
    checkPixelCount(image, file.string());
    writePngRows(
        file, image.width, image.height, [&](const Rgba8RowSink& sink) { sink(image.pixels.data(), image.height); }, text);
}

void writePngRows(const std::filesystem::path& file, uint32_t width, uint32_t height,
                  const std::function<void(const Rgba8RowSink&)>& produceRows, const PngText& text) {
    writeFileAtomically(file, [&](const std::filesystem::path& tmp) {
        std::unique_ptr<FILE, decltype(&std::fclose)> out(std::fopen(tmp.string().c_str(), "wb"), std::fclose);
        if (!out) throw ioError("write", file, errno);
        PngRowEncoder encoder(width, height, file.string(), out.get(), text);
        produceRows([&](const uint8_t* rows, uint32_t count) { encoder.writeRows(rows, count); });
        if (!encoder.complete())
            throw std::runtime_error("cannot write PNG " + file.string() + ": the image's rows stopped short of its height " +
                                     std::to_string(height));
        if (std::ferror(out.get()) || std::fflush(out.get()) != 0) throw ioError("write", file, errno);
        if (std::fclose(out.release()) != 0) throw ioError("write", file, errno);
    });
}

void writeHdr(const std::filesystem::path& file, const RgbaFloatImage& image) {
    if (image.pixels.size() != size_t(image.width) * image.height * 4)
        throw std::runtime_error("writeHdr: " + file.string() + ": pixel count does not match the size");
    writeFileAtomically(file, [&](const std::filesystem::path& tmp) {
        // stb's own file writer ignores failed writes; this callback keeps the first errno.
        struct Sink {
            FILE* file;
            int error;
        };
        std::unique_ptr<FILE, decltype(&std::fclose)> out(std::fopen(tmp.string().c_str(), "wb"), std::fclose);
        if (!out) throw ioError("write", file, errno);
        Sink sink{out.get(), 0};
        auto put = [](void* context, void* data, int size) {
            auto* s = static_cast<Sink*>(context);
            if (!s->error && std::fwrite(data, 1, size_t(size), s->file) != size_t(size)) s->error = errno ? errno : EIO;
        };
        if (!stbi_write_hdr_to_func(put, &sink, int(image.width), int(image.height), 4, image.pixels.data()))
            throw std::runtime_error("cannot write HDR " + file.string() + ": encoding failed");
        if (sink.error) throw ioError("write", file, sink.error);
        if (std::fflush(out.get()) != 0) throw ioError("write", file, errno);
        if (std::fclose(out.release()) != 0) throw ioError("write", file, errno);
    });
}

Rgba8Image readPng(const std::filesystem::path& file) {
    int w = 0, h = 0, comp = 0;
    unsigned char* data = stbi_load(file.string().c_str(), &w, &h, &comp, 4);
    if (!data) throw InputError(file.string() + ": cannot read image (" + std::string(stbi_failure_reason()) + ")");
    Rgba8Image image;
    image.width = uint32_t(w);
    image.height = uint32_t(h);
    image.pixels.assign(data, data + size_t(w) * h * 4);
    stbi_image_free(data);
    return image;
}

PngText readPngText(const std::filesystem::path& file) {
    std::unique_ptr<FILE, decltype(&std::fclose)> in(std::fopen(file.string().c_str(), "rb"), std::fclose);
    if (!in) throw InputError(file.string() + ": cannot read image (" + std::strerror(errno) + ")");
    std::unique_ptr<spng_ctx, decltype(&spng_ctx_free)> ctx(spng_ctx_new(0), spng_ctx_free);
    if (!ctx) throw std::runtime_error("readPngText: out of memory");
    uint32_t count = 0;
    int error = spng_set_png_file(ctx.get(), in.get());
    if (!error) error = spng_get_text(ctx.get(), nullptr, &count);
    if (error == SPNG_ECHUNKAVAIL) return {}; // no text chunk
    if (error) throw InputError(file.string() + ": cannot read its text chunks (" + spng_strerror(error) + ")");
    std::vector<spng_text> chunks(count);
    error = spng_get_text(ctx.get(), chunks.data(), &count);
    if (error) throw InputError(file.string() + ": cannot read its text chunks (" + spng_strerror(error) + ")");
    PngText text;
    for (const spng_text& chunk : chunks) text.emplace_back(chunk.keyword, std::string(chunk.text, chunk.length));
    return text;
}

} // namespace obscura
