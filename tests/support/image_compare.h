#pragma once
// Golden-image comparison for the render tests.
//
// Metric (stated once, used everywhere): per channel absolute difference d in 0..255 over
// R, G, B and A. An image passes when
//   mean(d) <= meanTolerance            (default 0.5)   and
//   share of pixels whose max channel d > pixelThreshold (default 8)  <= outlierShare (default 0.2 %).
// llvmpipe compiles for the host CPU, so images differ by +-1 between CPUs of different makes;
// the mean bound absorbs that, the outlier budget absorbs edge pixels that flip.
// On failure the actual image and a diff image (|d| x 8) are written to $OBSCURA_TEST_OUTPUT.
// OBSCURA_UPDATE_GOLDENS=1 writes the actual image as the new golden instead of comparing.
#include <string>

#include <gtest/gtest.h>

#include "image/image_io.h"

namespace obscura::test {

struct CompareTolerance {
    double meanTolerance = 0.5;
    int pixelThreshold = 8;
    double outlierShare = 0.002;
};

struct CompareResult {
    bool sizeMatches = false;
    double meanError = 0;
    int maxError = 0;
    double outlierShare = 0;
    double psnr = 0;
    bool passed = false;
    std::string describe() const;
};

CompareResult compareImages(const Rgba8Image& actual, const Rgba8Image& expected, const CompareTolerance& tolerance = {});
Rgba8Image diffImage(const Rgba8Image& a, const Rgba8Image& b);

// Compares with tests/golden/<name>.png (or regenerates it); returns a gtest-ready message.
// An image that is one flat colour fails outright: a render test must not pass on a blank image.
::testing::AssertionResult matchesGolden(const std::string& name, const Rgba8Image& actual,
                                         const CompareTolerance& tolerance = {});

// Fraction of pixels that differ from the most common colour (a blank image gives 0).
double nonBackgroundShare(const Rgba8Image& image);

std::string outputDir();
std::string sourcePath(const std::string& relative);

} // namespace obscura::test
