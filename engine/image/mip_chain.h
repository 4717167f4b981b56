#pragma once
// A full mip chain computed on the CPU (stb_image_resize, box filter: each texel of level l+1 is
// the mean of the 2x2 texels of level l it covers, as glGenerateMipmap and a linear blit make
// it for even sizes), sRGB-correct for sRGB data: colour is averaged in linear light, alpha
// linearly and not weighted into the colour.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace obscura {

struct MipLevel {
    uint32_t width = 0, height = 0;
    size_t offset = 0; // bytes from the chain's start; every layer of the level, layer after layer
};

template <typename Texel> struct MipChain {
    std::vector<Texel> data; // RGBA, 4 values a texel
    std::vector<MipLevel> levels;
};

enum class MipColorSpace { Linear, Srgb };

// `layers` images of width x height RGBA, layer after layer, become `levelCount` levels (level 0
// a copy of the input; each next level halves each side, at least 1).
MipChain<uint8_t> buildMipChain(const uint8_t* rgba8, uint32_t width, uint32_t height, uint32_t layers, uint32_t levelCount,
                                MipColorSpace space);
MipChain<float> buildMipChain(const float* rgbaFloat, uint32_t width, uint32_t height, uint32_t layers, uint32_t levelCount);

} // namespace obscura
