// The comparison metric (engine/image/image_compare.h) on images with known differences, the
// --tolerance syntax, and atomic file writes (engine/util/atomic_file.h).
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "image/image_compare.h"
#include "support/image_compare.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace obscura::test {
namespace {

Rgba8Image gradient(uint32_t w, uint32_t h) {
    Rgba8Image image{w, h, std::vector<uint8_t>(size_t(w) * h * 4)};
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            uint8_t* p = &image.pixels[(size_t(y) * w + x) * 4];
            p[0] = uint8_t(x * 255 / (w - 1)), p[1] = uint8_t(y * 255 / (h - 1)), p[2] = 128, p[3] = 255;
        }
    return image;
}

TEST(ImageCompare, ConstantOffsetGivesTheClosedFormFigures) {
    // +3 on R, G and B of every pixel (-3 where +3 would clip), alpha untouched: every pixel has
    // channel differences (3, 3, 3, 0), so mean = 9/4, mean square = 27/4, max = 3.
    const Rgba8Image a = gradient(64, 48);
    Rgba8Image b = a;
    for (size_t i = 0; i < b.pixels.size(); ++i)
        if (i % 4 != 3) b.pixels[i] = uint8_t(b.pixels[i] <= 252 ? b.pixels[i] + 3 : b.pixels[i] - 3);
    const CompareResult r = compareImages(a, b);
    ASSERT_TRUE(r.sizeMatches);
    EXPECT_DOUBLE_EQ(r.meanError, 2.25);
    EXPECT_EQ(r.maxError, 3);
    EXPECT_NEAR(r.psnr, 10.0 * std::log10(255.0 * 255.0 / 6.75), 1e-9);
    EXPECT_EQ(r.outlierShare, 0.0);
    EXPECT_FALSE(r.passed) << "mean 2.25 is above the default 0.5";
    CompareTolerance loose;
    loose.meanTolerance = 2.25;
    EXPECT_TRUE(compareImages(a, b, loose).passed);
    loose.pixelThreshold = 2;
    const CompareResult strictPixels = compareImages(a, b, loose);
    EXPECT_EQ(strictPixels.outlierShare, 1.0) << "every pixel has a channel difference of 3 > 2";
    EXPECT_FALSE(strictPixels.passed);
    loose.pixelThreshold = 8;
    loose.minPsnr = 40; // 39.85 dB
    EXPECT_FALSE(compareImages(a, b, loose).passed);
    EXPECT_NE(compareImages(a, b, loose).explain(loose).find("PSNR below 40"), std::string::npos);
}

TEST(ImageCompare, OutlierShareCountsPixelsNotChannels) {
    const Rgba8Image a = gradient(100, 10); // 1000 pixels
    Rgba8Image b = a;
    for (int p = 0; p < 3; ++p) b.pixels[size_t(p) * 4 + 1] ^= 0x80; // 3 pixels, one channel each, d = 128
    const CompareResult r = compareImages(a, b);
    EXPECT_DOUBLE_EQ(r.outlierShare, 0.003);
    EXPECT_EQ(r.maxError, 128);
    EXPECT_FALSE(r.passed) << "0.3 % of pixels above 8 exceeds the default 0.2 %";
    b.pixels[1] = a.pixels[1];
    EXPECT_TRUE(compareImages(a, b).passed) << compareImages(a, b).describe();
}

TEST(ImageCompare, DifferentSizesNeverPassAndTheDiffMarksTheMissingArea) {
    const Rgba8Image a = gradient(32, 32), b = gradient(32, 16);
    const CompareResult r = compareImages(a, b, CompareTolerance{255, 255, 1.0});
    EXPECT_FALSE(r.sizeMatches);
    EXPECT_FALSE(r.passed);
    EXPECT_NE(r.describe().find("32x32 rendered, 32x16 expected"), std::string::npos) << r.describe();
    const Rgba8Image d = diffImage(a, b);
    ASSERT_EQ(d.height, 32u);
    const uint8_t* outside = &d.pixels[(size_t(20) * 32 + 5) * 4];
    EXPECT_EQ(outside[0], 255);
    EXPECT_EQ(outside[1], 0);
    EXPECT_EQ(outside[2], 255);
}

TEST(ImageCompare, DiffIsEightTimesTheDifferenceClamped) {
    const Rgba8Image a = gradient(16, 16);
    Rgba8Image b = a;
    b.pixels[0] = uint8_t(a.pixels[0] + 5);   // d = 5 -> 40
    b.pixels[5] = uint8_t(a.pixels[5] + 100); // d = 100 -> 255
    const Rgba8Image d = diffImage(a, b);
    EXPECT_EQ(d.pixels[0], 40);
    EXPECT_EQ(d.pixels[5], 255);
    EXPECT_EQ(d.pixels[2], 0);
    EXPECT_EQ(d.pixels[3], 255) << "alpha is opaque";
}

TEST(ImageCompare, ToleranceSpecs) {
    const CompareTolerance defaults = parseTolerance("");
    EXPECT_EQ(defaults.meanTolerance, 0.5);
    EXPECT_EQ(defaults.pixelThreshold, 8);
    EXPECT_EQ(defaults.outlierShare, 0.002);
    EXPECT_EQ(defaults.minPsnr, 0.0);
    const CompareTolerance t = parseTolerance("mean=1.5,threshold=3,outliers=2%,psnr=35");
    EXPECT_EQ(t.meanTolerance, 1.5);
    EXPECT_EQ(t.pixelThreshold, 3);
    EXPECT_DOUBLE_EQ(t.outlierShare, 0.02);
    EXPECT_EQ(t.minPsnr, 35.0);
    EXPECT_DOUBLE_EQ(parseTolerance("outliers=0.5").outlierShare, 0.005);
    for (const char* bad : {"mean", "mean=x", "mean=-1", "threshold=2.5", "outliers=101", "colour=3", "psnr=1e999"}) {
        try {
            parseTolerance(bad);
            ADD_FAILURE() << bad << " was accepted";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
        }
    }
}

TEST(AtomicFile, AFailedWriteLeavesTheOldFileAndNoTemporary) {
    namespace fs = std::filesystem;
    const fs::path folder = fs::path(outputDir()) / "atomic";
    fs::remove_all(folder);
    fs::create_directories(folder);
    const fs::path file = folder / "out.txt";
    writeTextFile(file, "old content\n");
    EXPECT_THROW(writeFileAtomically(file,
                                     [](const fs::path& tmp) {
                                         std::ofstream(tmp) << "half of the new";
                                         throw std::runtime_error("interrupted");
                                     }),
                 std::runtime_error);
    std::ifstream in(file);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "old content");
    size_t entries = 0;
    for (const auto& e : fs::directory_iterator(folder)) entries += (void(e), 1);
    EXPECT_EQ(entries, 1u) << "the temporary file was removed";
}

TEST(AtomicFile, PngsAreRenamedIntoPlace) {
    namespace fs = std::filesystem;
    const fs::path folder = fs::path(outputDir()) / "atomic_png";
    fs::remove_all(folder);
    fs::create_directories(folder);
    const Rgba8Image image = gradient(8, 8);
    writePng(folder / "a.png", image);
    EXPECT_EQ(readPng(folder / "a.png").pixels, image.pixels);
    size_t entries = 0;
    for (const auto& e : fs::directory_iterator(folder)) entries += (void(e), 1);
    EXPECT_EQ(entries, 1u);
    EXPECT_THROW(writePng(folder / "no-such-folder" / "b.png", image), std::runtime_error);
}

// The difference in context: where the images agree, the expected image in greys (brighter
// where it is brighter); where a pixel differs by more than the threshold, red; by less, amber.
TEST(ImageCompare, ContextDiffFadesTheExpectedImageUnderTheDifference) {
    const Rgba8Image expected = gradient(16, 8);
    Rgba8Image actual = expected;
    actual.pixels[(3 * 16 + 5) * 4 + 1] += 40; // (5, 3): 40 above the threshold 8
    actual.pixels[(6 * 16 + 2) * 4 + 0] -= 3;  // (2, 6): 3, below it
    const Rgba8Image context = contextDiffImage(actual, expected, 8);
    ASSERT_EQ(context.width, 16u);
    ASSERT_EQ(context.height, 8u);
    auto at = [&](uint32_t x, uint32_t y) { return &context.pixels[(size_t(y) * 16 + x) * 4]; };
    for (uint32_t x = 0; x < 16; ++x) {
        const uint8_t* p = at(x, 1);
        EXPECT_EQ(p[0], p[1]) << x;
        EXPECT_EQ(p[1], p[2]) << x;
        EXPECT_GE(p[0], 96) << "faded: no black";
        EXPECT_LE(p[0], 185) << "faded: no white";
        if (x > 0) {
            EXPECT_GE(p[0], at(x - 1, 1)[0]) << "the expected image's brightness, in order";
        }
    }
    const uint8_t* red = at(5, 3);
    EXPECT_GT(red[0], red[1] + 100);
    EXPECT_GT(red[0], red[2] + 100);
    const uint8_t* amber = at(2, 6);
    EXPECT_GT(amber[0], amber[2] + 40);
    EXPECT_GT(amber[1], amber[2] + 20) << "amber, not red";
    EXPECT_EQ(context.pixels[3], 255);
}

} // namespace
} // namespace obscura::test
