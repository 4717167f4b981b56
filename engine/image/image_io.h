#pragma once
// PNG through libspng (writing: zlib level 1, no row filter; see writePng) and stb_image
// (reading); Radiance HDR through stb_image_write.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace obscura {

struct Rgba8Image {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> pixels; // row 0 first, RGBA
};

struct RgbaFloatImage {
    uint32_t width = 0, height = 0;
    std::vector<float> pixels; // row 0 first, RGBA
};

// The PNG file's bytes (8-bit RGBA, lossless). Throws std::runtime_error naming `what` on failure.
std::vector<uint8_t> encodePng(const Rgba8Image& image, const std::string& what = "PNG");

// Throw InputError (reading) or std::runtime_error (writing) naming the file. Writes are
// atomic (util/atomic_file.h): the file appears whole or not at all.
void writePng(const std::filesystem::path& file, const Rgba8Image& image);
void writeHdr(const std::filesystem::path& file, const RgbaFloatImage& image);
Rgba8Image readPng(const std::filesystem::path& file);

} // namespace obscura
