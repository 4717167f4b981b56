// The CPU mip chain of uploaded textures (engine/image/mip_chain.h) against a double-precision
// box filter from the formulas: each texel of a level is the mean of the 2x2 texels it covers
// (2x1 where one side is already 1), sRGB colour averaged in linear light (IEC 61966-2-1),
// alpha averaged as it is.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "image/mip_chain.h"
#include "image/srgb.h"
#include "support/box_filter.h"

namespace obscura::test {
namespace {

double srgbToLinear(double c) { return srgbDecode(c); }
double linearToSrgb(double l) { return srgbEncode(l); }

// A deterministic image with every byte value in use and sharp steps (a hash of x, y, c, layer).
std::vector<uint8_t> pattern(uint32_t w, uint32_t h, uint32_t layers) {
    std::vector<uint8_t> v(size_t(w) * h * 4 * layers);
    for (size_t i = 0; i < v.size(); ++i) v[i] = uint8_t((i * 2654435761u) >> 13);
    return v;
}

// The level below `above` (aw x ah, RGBA8) in double precision, values in 0..255 unrounded.
std::vector<double> boxLevel(const uint8_t* above, uint32_t aw, uint32_t ah, bool srgb) {
    std::vector<double> out = boxFilteredLevel(aw, ah, [&](uint32_t x, uint32_t y, int c) {
        const double v = above[(size_t(y) * aw + x) * 4 + size_t(c)] / 255.0;
        return (srgb && c < 3) ? srgbToLinear(v) : v;
    });
    for (size_t k = 0; k < out.size(); ++k) out[k] = 255.0 * ((srgb && k % 4 < 3) ? linearToSrgb(out[k]) : out[k]);
    return out;
}

void expectChainIsBoxFiltered(uint32_t width, uint32_t height, uint32_t layers, MipColorSpace space) {
    const std::vector<uint8_t> input = pattern(width, height, layers);
    const uint32_t levels = uint32_t(std::bit_width(std::max(width, height)));
    const MipChain<uint8_t> chain = buildMipChain(input.data(), width, height, layers, levels, space);
    ASSERT_EQ(chain.levels.size(), levels);
    EXPECT_EQ(std::vector<uint8_t>(chain.data.begin(), chain.data.begin() + ptrdiff_t(input.size())), input) << "level 0";
    // 0.6 of a unit: the bound of the table-based float -> sRGB8 conversion stb uses (the D3D
    // rule); a linear value rounds to within 0.5.
    const double bound = space == MipColorSpace::Srgb ? 0.6 : 0.5 + 1e-3;
    for (uint32_t l = 1; l < levels; ++l) {
        const MipLevel& above = chain.levels[l - 1];
        const MipLevel& level = chain.levels[l];
        ASSERT_EQ(level.width, std::max(1u, width >> l));
        ASSERT_EQ(level.height, std::max(1u, height >> l));
        for (uint32_t layer = 0; layer < layers; ++layer) {
            const uint8_t* a = chain.data.data() + above.offset + size_t(above.width) * above.height * 4 * layer;
            const uint8_t* got = chain.data.data() + level.offset + size_t(level.width) * level.height * 4 * layer;
            const std::vector<double> expected = boxLevel(a, above.width, above.height, space == MipColorSpace::Srgb);
            for (size_t i = 0; i < expected.size(); ++i)
                ASSERT_NEAR(double(got[i]), expected[i], bound) << "level " << l << " layer " << layer << " value " << i;
        }
    }
}

TEST(MipChain, LinearLevelsAreTheMeanOfTheTwoByTwoTexelsAbove) { expectChainIsBoxFiltered(16, 8, 1, MipColorSpace::Linear); }

TEST(MipChain, SrgbColourIsAveragedInLinearLightAndAlphaAsItIs) { expectChainIsBoxFiltered(8, 16, 1, MipColorSpace::Srgb); }

TEST(MipChain, EveryCubeFaceGetsItsOwnChainLayerAfterLayer) { expectChainIsBoxFiltered(8, 8, 6, MipColorSpace::Srgb); }

TEST(MipChain, FloatLevelsAreExactMeans) {
    const uint32_t w = 4, h = 2;
    std::vector<float> input(size_t(w) * h * 4);
    for (size_t i = 0; i < input.size(); ++i) input[i] = float(i) * 0.25f - 1.5f; // HDR values, negatives too
    const MipChain<float> chain = buildMipChain(input.data(), w, h, 1, 3);
    ASSERT_EQ(chain.levels.size(), 3u);
    ASSERT_EQ(chain.levels[1].width, 2u);
    ASSERT_EQ(chain.levels[1].height, 1u);
    ASSERT_EQ(chain.levels[2].width, 1u);
    const float* level1 = chain.data.data() + chain.levels[1].offset / sizeof(float);
    for (uint32_t i = 0; i < 2; ++i)
        for (int c = 0; c < 4; ++c) {
            const double mean = (input[(0 * w + 2 * i) * 4 + c] + input[(0 * w + 2 * i + 1) * 4 + c] +
                                 input[(1 * w + 2 * i) * 4 + c] + input[(1 * w + 2 * i + 1) * 4 + c]) /
                                4.0;
            EXPECT_NEAR(level1[i * 4 + c], mean, 1e-6) << "texel " << i << " channel " << c;
        }
    const float* level2 = chain.data.data() + chain.levels[2].offset / sizeof(float);
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(level2[c], (level1[c] + level1[4 + c]) / 2.0, 1e-6) << "channel " << c;
}

} // namespace
} // namespace obscura::test
