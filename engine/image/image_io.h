#pragma once
// PNG through libspng (writing: image/png_encoder.h) and stb_image (reading); Radiance HDR
// through stb_image_write.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "image/png_encoder.h"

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
// `text`: tEXt chunks written with the image (image/png_encoder.h).
void writePng(const std::filesystem::path& file, const Rgba8Image& image, const PngText& text = {});
// Takes `count` tightly packed RGBA rows (width * 4 bytes each), the next ones from the top.
using Rgba8RowSink = std::function<void(const uint8_t* rows, uint32_t count)>;
// The same PNG file from rows produced in bands: `produceRows` is called once and must pass
// every row of the image, top first, to the sink it is given (the file is written as they
// come, so no whole copy of the image needs to exist). Throws std::runtime_error naming the
// file if it passes too many or too few rows.
void writePngRows(const std::filesystem::path& file, uint32_t width, uint32_t height,
                  const std::function<void(const Rgba8RowSink&)>& produceRows, const PngText& text = {});
void writeHdr(const std::filesystem::path& file, const RgbaFloatImage& image);
Rgba8Image readPng(const std::filesystem::path& file);
// The PNG's tEXt, zTXt and iTXt chunks before its image data, in file order (those after it are
// not read). Throws InputError naming the file when it is not a PNG.
PngText readPngText(const std::filesystem::path& file);

} // namespace obscura
