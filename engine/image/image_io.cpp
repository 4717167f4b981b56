#include "image/image_io.h"

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>

#include <spng.h>
#include <zlib.h>

#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image.h>
#include <stb_image_write.h>

#include "util/atomic_file.h"
#include "util/error.h"

namespace obscura {

std::vector<uint8_t> encodePng(const Rgba8Image& image, const std::string& what) {
    if (image.pixels.size() != size_t(image.width) * image.height * 4)
        throw std::runtime_error("writePng: " + what + ": pixel count does not match the size");
    std::unique_ptr<spng_ctx, decltype(&spng_ctx_free)> ctx(spng_ctx_new(SPNG_CTX_ENCODER), spng_ctx_free);
    if (!ctx) throw std::runtime_error("cannot write PNG " + what + ": out of memory");
    auto check = [&](int error, const char* step) {
        if (error) throw std::runtime_error("cannot write PNG " + what + ": " + step + ": " + spng_strerror(error));
    };
    // Speed over size: zlib's fastest level and no row filter. On rendered frames (large even
    // areas) this is both the fastest and the smallest of the filter choices at level 1; the
    // figures are in README.md (Benchmarks).
    check(spng_set_option(ctx.get(), SPNG_ENCODE_TO_BUFFER, 1), "buffer");
    check(spng_set_option(ctx.get(), SPNG_IMG_COMPRESSION_LEVEL, 1), "compression level");
    check(spng_set_option(ctx.get(), SPNG_IMG_COMPRESSION_STRATEGY, Z_DEFAULT_STRATEGY), "compression strategy");
    check(spng_set_option(ctx.get(), SPNG_FILTER_CHOICE, SPNG_FILTER_CHOICE_NONE), "filter choice");
    spng_ihdr ihdr{};
    ihdr.width = image.width;
    ihdr.height = image.height;
    ihdr.bit_depth = 8;
    ihdr.color_type = SPNG_COLOR_TYPE_TRUECOLOR_ALPHA;
    check(spng_set_ihdr(ctx.get(), &ihdr), "header");
    check(spng_encode_image(ctx.get(), image.pixels.data(), image.pixels.size(), SPNG_FMT_PNG, SPNG_ENCODE_FINALIZE), "encode");
    size_t size = 0;
    int error = 0;
    std::unique_ptr<void, decltype(&std::free)> buffer(spng_get_png_buffer(ctx.get(), &size, &error), std::free);
    check(error, "buffer");
    const auto* bytes = static_cast<const uint8_t*>(buffer.get());
    return std::vector<uint8_t>(bytes, bytes + size);
}

void writePng(const std::filesystem::path& file, const Rgba8Image& image) {
    const std::vector<uint8_t> bytes = encodePng(image, file.string());
    writeFileAtomically(file, [&](const std::filesystem::path& tmp) {
        std::unique_ptr<FILE, decltype(&std::fclose)> out(std::fopen(tmp.string().c_str(), "wb"), std::fclose);
        if (!out || std::fwrite(bytes.data(), 1, bytes.size(), out.get()) != bytes.size() || std::fflush(out.get()) != 0)
            throw std::runtime_error("cannot write PNG " + file.string());
    });
}

void writeHdr(const std::filesystem::path& file, const RgbaFloatImage& image) {
    if (image.pixels.size() != size_t(image.width) * image.height * 4)
        throw std::runtime_error("writeHdr: " + file.string() + ": pixel count does not match the size");
    writeFileAtomically(file, [&](const std::filesystem::path& tmp) {
        if (!stbi_write_hdr(tmp.string().c_str(), int(image.width), int(image.height), 4, image.pixels.data()))
            throw std::runtime_error("cannot write HDR " + file.string());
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

} // namespace obscura
