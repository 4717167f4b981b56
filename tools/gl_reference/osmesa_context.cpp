#define GL_GLEXT_PROTOTYPES 1 // before osmesa.h includes GL/gl.h
#include "osmesa_context.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <cstring>
#include <stdexcept>
#include <string>

namespace obscura::gl_reference {

OsMesaContext::OsMesaContext(uint32_t width, uint32_t height, bool srgb)
    : buffer_(size_t(width) * height * 4), width_(width), height_(height) {
    if (width == 0 || height == 0) throw std::invalid_argument("gl_reference: output size must not be zero");
    ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (!ctx_) throw std::runtime_error("gl_reference: OSMesaCreateContextExt failed");
    if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, GLsizei(width), GLsizei(height))) {
        OSMesaDestroyContext(ctx_);
        throw std::runtime_error("gl_reference: OSMesaMakeCurrent failed for " + std::to_string(width) + "x" +
                                 std::to_string(height));
    }
    if (srgb) {
        glGenFramebuffers(1, &framebuffer_);
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
        glGenRenderbuffers(1, &colorBuffer_);
        glBindRenderbuffer(GL_RENDERBUFFER, colorBuffer_);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_SRGB8_ALPHA8, GLsizei(width), GLsizei(height));
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colorBuffer_);
        glGenRenderbuffers(1, &depthBuffer_);
        glBindRenderbuffer(GL_RENDERBUFFER, depthBuffer_);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, GLsizei(width), GLsizei(height));
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depthBuffer_);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
            OSMesaDestroyContext(ctx_);
            throw std::runtime_error("gl_reference: the sRGB framebuffer object is incomplete");
        }
        glEnable(GL_FRAMEBUFFER_SRGB);
    }
    glViewport(0, 0, GLsizei(width), GLsizei(height));
}

OsMesaContext::~OsMesaContext() {
    makeCurrent();
    if (framebuffer_) {
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glDeleteFramebuffers(1, &framebuffer_);
        glDeleteRenderbuffers(1, &colorBuffer_);
        glDeleteRenderbuffers(1, &depthBuffer_);
    }
    OSMesaDestroyContext(ctx_);
}

void OsMesaContext::makeCurrent() const {
    if (OSMesaGetCurrentContext() == ctx_) return;
    OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, GLsizei(width_), GLsizei(height_));
    if (framebuffer_) glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
}

Rgba8Image OsMesaContext::read() const {
    makeCurrent();
    std::vector<uint8_t> bottomUp(size_t(width_) * height_ * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, GLsizei(width_), GLsizei(height_), GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
    Rgba8Image out;
    out.width = width_;
    out.height = height_;
    out.pixels.resize(bottomUp.size());
    const size_t row = size_t(width_) * 4;
    for (uint32_t y = 0; y < height_; ++y) // GL's row 0 is the bottom
        std::memcpy(&out.pixels[y * row], &bottomUp[(height_ - 1 - y) * row], row);
    return out;
}

} // namespace obscura::gl_reference
