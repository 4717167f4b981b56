// The CPU mip chain of uploaded textures (engine/image/mip_chain.h) against Mesa's own
// glGenerateMipmap through OSMesa, the mips the GL fixed function samples. Each step is compared
// on its own: the CPU filter applied to GL's level l-1 is within one unit of GL's level l (both
// round the same mean of 2x2 texels; the rounding may differ), for linear and sRGB textures.
// Over the whole chain the differences of the levels above add up, so those are only counted.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include "image/mip_chain.h"
#include "osmesa_context.h"

namespace obscura::test {
namespace {

void expectChainMatchesGlGenerateMipmap(bool srgb) {
    const uint32_t w = 32, h = 16, levels = 6;
    std::vector<uint8_t> pixels(size_t(w) * h * 4);
    for (size_t i = 0; i < pixels.size(); ++i) pixels[i] = uint8_t((i * 2654435761u) >> 13);
    const MipChain<uint8_t> chain =
        buildMipChain(pixels.data(), w, h, 1, levels, srgb ? MipColorSpace::Srgb : MipColorSpace::Linear);

    gl_reference::OsMesaContext context(4, 4, false);
    context.makeCurrent();
    GLuint texture = 0;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8, GLsizei(w), GLsizei(h), 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 pixels.data());
    glGenerateMipmap(GL_TEXTURE_2D);
    int worst = 0, worstChained = 0;
    size_t differing = 0, total = 0;
    std::vector<uint8_t> above = pixels;
    for (uint32_t l = 1; l < levels; ++l) {
        const MipLevel& level = chain.levels[l];
        std::vector<uint8_t> gl(size_t(level.width) * level.height * 4);
        glGetTexImage(GL_TEXTURE_2D, GLint(l), GL_RGBA, GL_UNSIGNED_BYTE, gl.data());
        ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
        const MipChain<uint8_t> step = buildMipChain(above.data(), std::max(1u, w >> (l - 1)), std::max(1u, h >> (l - 1)), 1, 2,
                                                     srgb ? MipColorSpace::Srgb : MipColorSpace::Linear);
        for (size_t i = 0; i < gl.size(); ++i) {
            const int d = std::abs(int(gl[i]) - int(step.data[step.levels[1].offset + i]));
            worst = std::max(worst, d);
            differing += d != 0;
            ++total;
            ASSERT_LE(d, 1) << "level " << l << " value " << i << ": GL " << int(gl[i]) << ", CPU filter of GL's level above "
                            << int(step.data[step.levels[1].offset + i]);
            worstChained = std::max(worstChained, std::abs(int(gl[i]) - int(chain.data[level.offset + i])));
        }
        above = gl;
    }
    glDeleteTextures(1, &texture);
    std::printf("%s: %zu of %zu values of a step differ from glGenerateMipmap's (by at most %d); whole chain: at most %d\n",
                srgb ? "sRGB" : "linear", differing, total, worst, worstChained);
}

TEST(MipChainAgainstGl, LinearLevelsMatchGlGenerateMipmap) { expectChainMatchesGlGenerateMipmap(false); }
TEST(MipChainAgainstGl, SrgbLevelsMatchGlGenerateMipmap) { expectChainMatchesGlGenerateMipmap(true); }

} // namespace
} // namespace obscura::test
