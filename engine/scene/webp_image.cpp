#include "scene/webp_image.h"

#include <cstring>

#include <webp/decode.h>

namespace obscura::scene {

bool isWebp(const unsigned char* b, size_t n) {
    return n >= 12 && std::memcmp(b, "RIFF", 4) == 0 && std::memcmp(b + 8, "WEBP", 4) == 0;
}

bool webpDeclaredSize(const unsigned char* bytes, size_t size, uint32_t* width, uint32_t* height) {
    int w = 0, h = 0;
    if (!WebPGetInfo(bytes, size, &w, &h) || w <= 0 || h <= 0) return false;
    *width = uint32_t(w);
    *height = uint32_t(h);
    return true;
}

bool decodeWebp(const unsigned char* bytes, size_t size, uint32_t width, uint32_t height, std::vector<uint8_t>* rgba) {
    rgba->assign(size_t(width) * height * 4, 0);
    return WebPDecodeRGBAInto(bytes, size, rgba->data(), rgba->size(), int(width * 4)) != nullptr;
}

} // namespace obscura::scene
