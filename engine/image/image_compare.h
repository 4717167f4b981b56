#pragma once
// Image comparison: the one metric that obscura-render --expect, the golden tests and the
// gallery test all use.
//
// Per channel absolute difference d in 0..255 over R, G, B and A. An image passes when
//   mean(d) <= meanTolerance                                    (default 0.5)   and
//   the share of pixels whose largest channel d > pixelThreshold (default 8)
//                                              <= outlierShare  (default 0.2 %)  and
//   PSNR >= minPsnr, where PSNR = 10 log10(255^2 / mean(d^2))   (default 0: not checked).
// Images of different sizes never pass. llvmpipe compiles for the host CPU, so images differ
// by +-1 between CPUs of different makes; the mean bound absorbs that, the outlier budget
// absorbs edge pixels that flip.
#include <string>

#include "image/image_io.h"

namespace obscura {

struct CompareTolerance {
    double meanTolerance = 0.5;
    int pixelThreshold = 8;
    double outlierShare = 0.002; // a fraction (0.002 = 0.2 %)
    double minPsnr = 0;          // dB; 0 turns the PSNR bound off
    std::string describe() const;
};

// "mean=0.5,threshold=8,outliers=0.2%,psnr=40": any subset of the keys, the rest keep their
// defaults; outliers is a percentage (the % sign is optional). Throws InputError naming the
// bad key or value.
CompareTolerance parseTolerance(const std::string& spec);

struct CompareResult {
    bool sizeMatches = false;
    uint32_t actualWidth = 0, actualHeight = 0, expectedWidth = 0, expectedHeight = 0;
    double meanError = 0;
    int maxError = 0;
    double outlierShare = 0;
    double psnr = 0; // 99 for identical images
    bool passed = false;
    // "mean 0.12/255, outliers 0.05 % (> 8), PSNR 51.3 dB, max 14/255", or the two sizes.
    std::string describe() const;
    // describe() plus, for a failure, which bound was exceeded.
    std::string explain(const CompareTolerance& tolerance) const;
};

CompareResult compareImages(const Rgba8Image& actual, const Rgba8Image& expected, const CompareTolerance& tolerance = {});

// |actual - expected| x 8 per colour channel, alpha 255; of the actual image's size (pixels
// outside the expected image, when the sizes differ, are magenta).
Rgba8Image diffImage(const Rgba8Image& actual, const Rgba8Image& expected);

// The difference in its context, for a reader: the expected image faded to greys (luminance
// 0..255 mapped to 96..185) under the pixels that differ, drawn in red (largest channel
// difference above `pixelThreshold`, stronger as it grows to 64) or amber (1..threshold).
// Of the actual image's size; pixels outside the expected image (sizes differ) are magenta.
Rgba8Image contextDiffImage(const Rgba8Image& actual, const Rgba8Image& expected, int pixelThreshold);

// Fraction of pixels that differ from the most common colour (a blank image gives 0).
double nonBackgroundShare(const Rgba8Image& image);

} // namespace obscura
