#include "image/mip_chain.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#define STB_IMAGE_RESIZE_IMPLEMENTATION
#include <stb_image_resize.h>

namespace obscura {

namespace {

constexpr int kChannels = 4;
constexpr int kAlpha = 3;

template <typename Texel, typename Resize>
MipChain<Texel> build(const Texel* input, uint32_t width, uint32_t height, uint32_t layers, uint32_t levelCount, Resize resize) {
    MipChain<Texel> chain;
    size_t total = 0;
    uint32_t w = width, h = height;
    for (uint32_t l = 0; l < levelCount; ++l) {
        chain.levels.push_back({w, h, total * sizeof(Texel)});
        total += size_t(w) * h * kChannels * layers;
        w = std::max(1u, w / 2);
        h = std::max(1u, h / 2);
    }
    chain.data.resize(total);
    std::copy(input, input + size_t(width) * height * kChannels * layers, chain.data.begin());
    for (uint32_t l = 1; l < levelCount; ++l) {
        const MipLevel& src = chain.levels[l - 1];
        const MipLevel& dst = chain.levels[l];
        for (uint32_t layer = 0; layer < layers; ++layer) {
            const Texel* from =
                chain.data.data() + src.offset / sizeof(Texel) + size_t(src.width) * src.height * kChannels * layer;
            Texel* to = chain.data.data() + dst.offset / sizeof(Texel) + size_t(dst.width) * dst.height * kChannels * layer;
            if (!resize(from, int(src.width), int(src.height), to, int(dst.width), int(dst.height)))
                throw std::runtime_error("mip level " + std::to_string(l) + " (" + std::to_string(dst.width) + "x" +
                                         std::to_string(dst.height) + "): stb_image_resize failed");
        }
    }
    return chain;
}

} // namespace

MipChain<uint8_t> buildMipChain(const uint8_t* rgba8, uint32_t width, uint32_t height, uint32_t layers, uint32_t levelCount,
                                MipColorSpace space) {
    const stbir_colorspace colorspace = space == MipColorSpace::Srgb ? STBIR_COLORSPACE_SRGB : STBIR_COLORSPACE_LINEAR;
    return build(
        rgba8, width, height, layers, levelCount, [colorspace](const uint8_t* from, int sw, int sh, uint8_t* to, int dw, int dh) {
            // ALPHA_PREMULTIPLIED: the colour is not weighted by alpha (GL's mips are not).
            return stbir_resize_uint8_generic(from, sw, sh, 0, to, dw, dh, 0, kChannels, kAlpha, STBIR_FLAG_ALPHA_PREMULTIPLIED,
                                              STBIR_EDGE_CLAMP, STBIR_FILTER_BOX, colorspace, nullptr) != 0;
        });
}

MipChain<float> buildMipChain(const float* rgbaFloat, uint32_t width, uint32_t height, uint32_t layers, uint32_t levelCount) {
    return build(rgbaFloat, width, height, layers, levelCount, [](const float* from, int sw, int sh, float* to, int dw, int dh) {
        return stbir_resize_float_generic(from, sw, sh, 0, to, dw, dh, 0, kChannels, kAlpha, STBIR_FLAG_ALPHA_PREMULTIPLIED,
                                          STBIR_EDGE_CLAMP, STBIR_FILTER_BOX, STBIR_COLORSPACE_LINEAR, nullptr) != 0;
    });
}

} // namespace obscura
