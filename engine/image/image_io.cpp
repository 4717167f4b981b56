#include "image/image_io.h"

#include <stdexcept>

#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image.h>
#include <stb_image_write.h>

#include "util/error.h"

namespace obscura {

void writePng(const std::filesystem::path& file, const Rgba8Image& image) {
    if (image.pixels.size() != size_t(image.width) * image.height * 4)
        throw std::runtime_error("writePng: " + file.string() + ": pixel count does not match the size");
    if (!stbi_write_png(file.string().c_str(), int(image.width), int(image.height), 4, image.pixels.data(),
                        int(image.width * 4)))
        throw std::runtime_error("cannot write PNG " + file.string());
}

void writeHdr(const std::filesystem::path& file, const RgbaFloatImage& image) {
    if (image.pixels.size() != size_t(image.width) * image.height * 4)
        throw std::runtime_error("writeHdr: " + file.string() + ": pixel count does not match the size");
    if (!stbi_write_hdr(file.string().c_str(), int(image.width), int(image.height), 4, image.pixels.data()))
        throw std::runtime_error("cannot write HDR " + file.string());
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
