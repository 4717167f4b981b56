// PNG writing (libspng) checked by other code: stb_image decodes the file back to the exact
// pixels, and every chunk's CRC matches zlib's crc32 (strict decoders refuse a bad one).
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>

#include <gtest/gtest.h>
#include <stb_image.h>
#include <zlib.h>

#include "image/image_io.h"
#include "support/image_compare.h"

namespace obscura::test {
namespace {

Rgba8Image noiseImage(uint32_t width, uint32_t height, uint32_t seed) {
    Rgba8Image image{width, height, std::vector<uint8_t>(size_t(width) * height * 4)};
    std::mt19937 random(seed);
    for (auto& v : image.pixels) v = uint8_t(random());
    return image;
}

// Even areas, gradients and edges, as a rendered frame has; alpha varies, with colour kept
// where alpha is 0 (no premultiplication may happen).
Rgba8Image frameLikeImage(uint32_t width, uint32_t height) {
    Rgba8Image image{width, height, std::vector<uint8_t>(size_t(width) * height * 4)};
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x) {
            uint8_t* p = &image.pixels[(size_t(y) * width + x) * 4];
            const bool disc =
                (x - width / 2.0) * (x - width / 2.0) + (y - height / 2.0) * (y - height / 2.0) < width * height / 9.0;
            p[0] = disc ? uint8_t(x * 255 / width) : 40;
            p[1] = disc ? uint8_t(y * 255 / height) : 40;
            p[2] = uint8_t((x / 8 + y / 8) % 2 ? 200 : 20);
            p[3] = uint8_t(x % 5 == 0 ? 0 : 255);
        }
    return image;
}

std::vector<uint8_t> decodeWithStb(const std::vector<uint8_t>& png, int& width, int& height) {
    int channels = 0;
    unsigned char* data = stbi_load_from_memory(png.data(), int(png.size()), &width, &height, &channels, 4);
    if (!data) return {};
    std::vector<uint8_t> pixels(data, data + size_t(width) * height * 4);
    stbi_image_free(data);
    return pixels;
}

uint32_t bigEndian(const uint8_t* p) { return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | p[3]; }

// Walks the chunks; returns their types, or an empty list if a length or CRC is wrong.
std::vector<std::string> chunksWithValidCrc(const std::vector<uint8_t>& png) {
    static const uint8_t signature[8] = {137, 80, 78, 71, 13, 10, 26, 10};
    if (png.size() < 8 || !std::equal(signature, signature + 8, png.begin())) return {};
    std::vector<std::string> types;
    size_t at = 8;
    while (at + 12 <= png.size()) {
        const uint32_t length = bigEndian(&png[at]);
        if (at + 12 + length > png.size()) return {};
        const uint32_t crc = uint32_t(crc32(0, &png[at + 4], 4 + length));
        if (crc != bigEndian(&png[at + 8 + length])) return {};
        types.emplace_back(reinterpret_cast<const char*>(&png[at + 4]), 4);
        at += 12 + length;
    }
    return at == png.size() ? types : std::vector<std::string>{};
}

void expectRoundTrip(const Rgba8Image& image, const char* what) {
    const std::vector<uint8_t> png = encodePng(image);
    int width = 0, height = 0;
    const std::vector<uint8_t> decoded = decodeWithStb(png, width, height);
    ASSERT_FALSE(decoded.empty()) << what << ": stb_image cannot decode it: " << stbi_failure_reason();
    EXPECT_EQ(uint32_t(width), image.width) << what;
    EXPECT_EQ(uint32_t(height), image.height) << what;
    EXPECT_TRUE(decoded == image.pixels) << what << ": decoded pixels differ from the written ones";
    const auto chunks = chunksWithValidCrc(png);
    ASSERT_FALSE(chunks.empty()) << what << ": a chunk length or CRC is wrong";
    EXPECT_EQ(chunks.front(), "IHDR") << what;
    EXPECT_EQ(chunks.back(), "IEND") << what;
    // 8-bit RGBA, as written.
    EXPECT_EQ(png[8 + 8 + 8], 8) << what << ": bit depth";
    EXPECT_EQ(png[8 + 8 + 9], 6) << what << ": colour type (RGBA)";
}

TEST(PngWriting, DecodesToTheExactPixels) {
    expectRoundTrip(noiseImage(1, 1, 1), "1x1 noise");
    expectRoundTrip(noiseImage(3, 7, 2), "3x7 noise");
    expectRoundTrip(noiseImage(257, 131, 3), "257x131 noise");
    expectRoundTrip(frameLikeImage(1024, 1024), "1024x1024 frame-like");
    expectRoundTrip(frameLikeImage(640, 360), "640x360 frame-like");
}

TEST(PngWriting, FileOnDiskDecodesToTheExactPixels) {
    const Rgba8Image image = frameLikeImage(320, 200);
    const std::string file = outputDir() + "/png_round_trip.png";
    writePng(file, image);
    std::ifstream in(file, std::ios::binary);
    const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_TRUE(bytes == encodePng(image)) << "the file holds what encodePng returns";
    EXPECT_TRUE(readPng(file).pixels == image.pixels);
}

std::vector<uint8_t> fileBytes(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// obscura-render writes a frame as its readback bands come (writePngRows): the file is the one
// the whole image gives, whatever the bands.
TEST(PngWriting, RowsWrittenInBandsGiveTheSameFileAsTheWholeImage) {
    const Rgba8Image image = frameLikeImage(300, 257);
    const std::vector<uint8_t> whole = encodePng(image);
    const size_t rowBytes = size_t(image.width) * 4;
    const std::string file = outputDir() + "/png_rows.png";
    for (uint32_t band : {1u, 7u, 64u, 257u}) {
        writePngRows(file, image.width, image.height, [&](const Rgba8RowSink& sink) {
            for (uint32_t row = 0; row < image.height; row += band)
                sink(&image.pixels[row * rowBytes], std::min(band, image.height - row));
        });
        EXPECT_TRUE(fileBytes(file) == whole) << "bands of " << band << " rows";
        EXPECT_TRUE(readPng(file).pixels == image.pixels) << "bands of " << band << " rows";
    }
}

TEST(PngWriting, TooFewOrTooManyRowsAreRefusedAndLeaveNoFile) {
    const Rgba8Image image = frameLikeImage(16, 10);
    const std::string file = outputDir() + "/png_rows_refused.png";
    std::filesystem::remove(file);
    for (uint32_t rows : {9u, 11u}) {
        const std::vector<uint8_t> pixels(size_t(image.width) * 4 * rows, 128);
        try {
            writePngRows(file, image.width, image.height, [&](const Rgba8RowSink& sink) { sink(pixels.data(), rows); });
            ADD_FAILURE() << rows << " rows of 10 were accepted";
        } catch (const std::runtime_error& e) {
            EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << "the error names the file: " << e.what();
        }
        EXPECT_FALSE(std::filesystem::exists(file)) << rows << " rows of 10 left a file";
    }
}

TEST(PngWriting, RefusesAMismatchedPixelCountAndAnUnwritablePath) {
    Rgba8Image bad{4, 4, std::vector<uint8_t>(10)};
    EXPECT_THROW(encodePng(bad), std::runtime_error);
    EXPECT_THROW(writePng("/nonexistent-folder/x.png", noiseImage(2, 2, 4)), std::runtime_error);
}

// tEXt chunks (an expected image's provenance) are written before the image data with valid
// CRCs, read back by readPngText, and leave the pixels as they were.
TEST(PngWriting, TextChunksAreWrittenBeforeTheImageAndReadBack) {
    const std::string file = outputDir() + "/png_text.png";
    const Rgba8Image image = noiseImage(23, 9, 7);
    const PngText text = {{"Software", "obscura-render test"}, {"Obscura device", "llvmpipe (LLVM 15.0.6, 256 bits)"}};
    writePng(file, image, text);
    const std::vector<uint8_t> bytes = fileBytes(file);
    const auto chunks = chunksWithValidCrc(bytes);
    ASSERT_FALSE(chunks.empty()) << "a chunk length or CRC is wrong";
    const auto firstText = std::find(chunks.begin(), chunks.end(), "tEXt");
    ASSERT_NE(firstText, chunks.end());
    EXPECT_EQ(std::count(chunks.begin(), chunks.end(), "tEXt"), 2);
    EXPECT_LT(firstText - chunks.begin(), std::find(chunks.begin(), chunks.end(), "IDAT") - chunks.begin());
    // The chunk's data as the PNG specification lays it out: keyword, NUL, text.
    const std::string raw(bytes.begin(), bytes.end());
    EXPECT_NE(raw.find(std::string("Obscura device") + '\0' + "llvmpipe (LLVM 15.0.6, 256 bits)"), std::string::npos);
    EXPECT_EQ(readPngText(file), text);
    EXPECT_EQ(readPng(file).pixels, image.pixels);
    writePng(file, image);
    EXPECT_TRUE(readPngText(file).empty());
}

} // namespace
} // namespace obscura::test
