#include "gl_textures.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <vector>

namespace obscura::gl_reference {
namespace {

GLint glFilter(int gltf, bool mag) {
    if (gltf < 0) return mag ? GL_LINEAR : GL_LINEAR_MIPMAP_LINEAR; // glTF default: trilinear
    return gltf;                                                    // glTF stores the GL enums
}

GLint glWrap(int gltf) { return gltf == 33071 ? GL_CLAMP_TO_EDGE : gltf == 33648 ? GL_MIRRORED_REPEAT : GL_REPEAT; }

bool usesMips(GLint minFilter) { return minFilter != GL_NEAREST && minFilter != GL_LINEAR; }

void upload(GLenum target, const scene::Image& img, bool srgb) {
    if (img.isHdr())
        glTexImage2D(target, 0, GL_RGBA32F, GLsizei(img.width), GLsizei(img.height), 0, GL_RGBA, GL_FLOAT, img.rgba32f.data());
    else
        glTexImage2D(target, 0, srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8, GLsizei(img.width), GLsizei(img.height), 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, img.rgba8.data()); // row 0 first: glTF UV (0,0) = texel row 0, as in Vulkan
}

void applySampler(GLenum target, const scene::Sampler& smp, bool cube) {
    const GLint minFilter = glFilter(smp.minFilter, false);
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, minFilter);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, glFilter(smp.magFilter, true));
    glTexParameteri(target, GL_TEXTURE_WRAP_S, cube ? GL_CLAMP_TO_EDGE : glWrap(smp.wrapS));
    glTexParameteri(target, GL_TEXTURE_WRAP_T, cube ? GL_CLAMP_TO_EDGE : glWrap(smp.wrapT));
    if (cube) {
        glTexParameteri(target, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
        glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS); // Vulkan cube sampling is always seamless
    }
    if (usesMips(minFilter)) glGenerateMipmap(target);
}

GlTexture create(GLenum target) {
    GlTexture t;
    t.target = target;
    glGenTextures(1, &t.name);
    glBindTexture(target, t.name);
    return t;
}

scene::Image grey(uint32_t w, uint32_t h) {
    scene::Image img;
    img.width = std::max(w, 1u);
    img.height = std::max(h, 1u);
    img.rgba8.assign(size_t(img.width) * img.height * 4, 200);
    return img;
}

// Level 0 of a stand-in in the internal format Obscura gives the map.
void uploadGrey(GLenum target, uint32_t w, uint32_t h, scene::MapFormat format) {
    const scene::Image img = grey(w, h);
    if (format == scene::MapFormat::RGBA8) {
        glTexImage2D(target, 0, GL_RGBA8, GLsizei(img.width), GLsizei(img.height), 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     img.rgba8.data());
        return;
    }
    const std::vector<float> texels(img.rgba8.size(), 200.0f / 255.0f);
    glTexImage2D(target, 0, format == scene::MapFormat::RGBA16F ? GL_RGBA16F : GL_RGBA32F, GLsizei(img.width),
                 GLsizei(img.height), 0, GL_RGBA, GL_FLOAT, texels.data());
}

} // namespace

scene::Sampler defaultCubeSampler() { return scene::Sampler{9729, 9729, 33071, 33071}; } // GL_LINEAR, GL_LINEAR

GlTexture make2D(const scene::Image& image, const scene::Sampler& sampler, bool srgb) {
    GlTexture t = create(GL_TEXTURE_2D);
    upload(GL_TEXTURE_2D, image, srgb);
    applySampler(GL_TEXTURE_2D, sampler, false);
    return t;
}

GlTexture makeCube(const std::array<const scene::Image*, 6>& faces, const scene::Sampler& sampler, bool srgb) {
    GlTexture t = create(GL_TEXTURE_CUBE_MAP);
    for (int f = 0; f < 6; ++f) upload(GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f), *faces[size_t(f)], srgb);
    applySampler(GL_TEXTURE_CUBE_MAP, sampler, true);
    return t;
}

GlTexture makeStandIn2D(uint32_t width, uint32_t height, const scene::Sampler& sampler, scene::MapFormat format) {
    GlTexture t = create(GL_TEXTURE_2D);
    uploadGrey(GL_TEXTURE_2D, width, height, format);
    applySampler(GL_TEXTURE_2D, sampler, false);
    return t;
}

GlTexture makeStandInCube(uint32_t size, const scene::Sampler& sampler, scene::MapFormat format) {
    GlTexture t = create(GL_TEXTURE_CUBE_MAP);
    for (int f = 0; f < 6; ++f) uploadGrey(GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f), size, size, format);
    applySampler(GL_TEXTURE_CUBE_MAP, sampler, true);
    return t;
}

} // namespace obscura::gl_reference
