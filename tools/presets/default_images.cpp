#include "default_images.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "image/image_io.h"

namespace obscura::presets {
namespace {

constexpr uint32_t kSize = 256;

std::vector<uint8_t> png(const std::function<uint8_t*(uint32_t x, uint32_t y, uint8_t* texel)>& fill) {
    Rgba8Image image;
    image.width = image.height = kSize;
    image.pixels.resize(size_t(kSize) * kSize * 4);
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) fill(x, y, &image.pixels[(size_t(y) * kSize + x) * 4]);
    return encodePng(image, "default preset image");
}

} // namespace

std::vector<uint8_t> defaultBumpHeightPng() {
    // 8 x 8 cells, each a smooth dome of radius 0.4 cells: height = cos^2 of the distance.
    return png([](uint32_t x, uint32_t y, uint8_t* t) {
        const double cell = kSize / 8.0;
        const double u = std::fmod(x + 0.5, cell) / cell - 0.5, v = std::fmod(y + 0.5, cell) / cell - 0.5;
        const double d = std::sqrt(u * u + v * v) / 0.4;
        const double h = d < 1 ? std::pow(std::cos(d * 1.5707963267948966), 2) : 0.0;
        const auto g = uint8_t(std::lround(255 * h));
        t[0] = t[1] = t[2] = g;
        t[3] = 255;
        return t;
    });
}

std::vector<uint8_t> defaultProjectorImagePng() {
    return png([](uint32_t x, uint32_t y, uint8_t* t) {
        const bool border = x < 8 || y < 8 || x >= kSize - 8 || y >= kSize - 8;
        const bool dark = ((x / 32) + (y / 32)) % 2 == 1;
        const bool marker = x >= 24 && x < 72 && y >= 24 && y < 72; // the image's top-left, to see its orientation
        const uint8_t r = border   ? 255
                          : marker ? 230
                          : dark   ? 40
                                   : 250,
                      g = border   ? 255
                          : marker ? 40
                          : dark   ? 70
                                   : 220,
                      b = border   ? 255
                          : marker ? 40
                          : dark   ? 160
                                   : 120;
        t[0] = r;
        t[1] = g;
        t[2] = b;
        t[3] = 255;
        return t;
    });
}

} // namespace obscura::presets
