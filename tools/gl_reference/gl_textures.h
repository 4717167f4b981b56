#pragma once
// Textures as a GL 2.1 program makes them: the glTF sampler's filters and wraps (glTF stores
// GL's enums), level 0 uploaded row 0 first, mipmaps by glGenerateMipmap where the
// minification filter uses them. Each function leaves the texture bound to its target.
#include <array>
#include <cstdint>

#include "scene/scene.h"

namespace obscura::gl_reference {

struct GlTexture {
    unsigned name = 0;
    unsigned target = 0; // GL_TEXTURE_2D or GL_TEXTURE_CUBE_MAP
};

// `srgb`: 8-bit images are colour data decoded from sRGB when sampled (Obscura's sRGB mode).
GlTexture make2D(const scene::Image& image, const scene::Sampler& sampler, bool srgb);
GlTexture makeCube(const std::array<const scene::Image*, 6>& faces, const scene::Sampler& sampler, bool srgb);
// Uniform grey, for timing only: the cost of sampling does not depend on the texels, but it does
// on the texel format and the filter, so a stand-in has the generated map's own format
// (GL_RGBA8, GL_RGBA16F or GL_RGBA32F, as Obscura's map) and sampler (its mipmaps included).
GlTexture makeStandIn2D(uint32_t width, uint32_t height, const scene::Sampler& sampler, scene::MapFormat format);
GlTexture makeStandInCube(uint32_t size, const scene::Sampler& sampler, scene::MapFormat format);

// A cube texture's sampler when the scene gives none (docs/scene-format.md): clamp-to-edge,
// GL_LINEAR minification and magnification, so no mipmap level is sampled.
scene::Sampler defaultCubeSampler();

} // namespace obscura::gl_reference
