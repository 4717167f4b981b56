#pragma once
// PNG through libspng (writing: image/png_encoder.h) and stb_image (reading); Radiance HDR
// through stb_image_write.
#include <cstdint>
#include <filesystem>
#include <functional>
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
// Takes `count` tightly packed RGBA rows (width * 4 bytes each), the next ones from the top.
using Rgba8RowSink = std::function<void(const uint8_t* rows, uint32_t count)>;
// The same PNG file from rows produced in bands: `produceRows` is called once and must pass
// every row of the image, top first, to the sink it is given (the file is written as they
// come, so no whole copy of the image needs to exist). Throws std::runtime_error naming the
// file if it passes too many or too few rows.
void writePngRows(const std::filesystem::path& file, uint32_t width, uint32_t height,
                  const std::function<void(const Rgba8RowSink&)>& produceRows);
void writeHdr(const std::filesystem::path& file, const RgbaFloatImage& image);
Rgba8Image readPng(const std::filesystem::path& file);

} // namespace obscura
