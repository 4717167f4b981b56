#pragma once
// WebP images (EXT_texture_webp) through libwebp: the declared size, then RGBA8 pixels.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace obscura::scene {

// "RIFF" .... "WEBP": the container's first 12 bytes.
bool isWebp(const unsigned char* bytes, size_t size);
// Width and height from the bitstream's header, without decoding; false if it has none.
bool webpDeclaredSize(const unsigned char* bytes, size_t size, uint32_t* width, uint32_t* height);
// Decodes to `width` x `height` RGBA8 (the size webpDeclaredSize gave); false on a corrupt stream.
bool decodeWebp(const unsigned char* bytes, size_t size, uint32_t width, uint32_t height, std::vector<uint8_t>* rgba);

} // namespace obscura::scene
