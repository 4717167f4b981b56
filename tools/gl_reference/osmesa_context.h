#pragma once
// An OSMesa context made current on a buffer of its own (RGBA8, 24-bit depth). In sRGB
// colour mode it draws into a framebuffer object with an sRGB colour buffer and
// GL_FRAMEBUFFER_SRGB, so blending and interpolation stay linear as in Vulkan's sRGB target.
#include <cstdint>
#include <vector>

#include <GL/osmesa.h>

#include "image/image_io.h"

namespace obscura::gl_reference {

class OsMesaContext {
public:
    // Throws std::runtime_error naming what failed.
    OsMesaContext(uint32_t width, uint32_t height, bool srgb);
    ~OsMesaContext();
    OsMesaContext(const OsMesaContext&) = delete;
    OsMesaContext& operator=(const OsMesaContext&) = delete;

    void makeCurrent() const;
    Rgba8Image read() const; // row 0 = top
    uint32_t width() const { return width_; }
    uint32_t height() const { return height_; }

private:
    OSMesaContext ctx_ = nullptr;
    mutable std::vector<uint8_t> buffer_; // OSMesa draws here
    uint32_t width_, height_;
    unsigned framebuffer_ = 0, colorBuffer_ = 0, depthBuffer_ = 0;
};

} // namespace obscura::gl_reference
