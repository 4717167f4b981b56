// image/srgb.h, the one sRGB transfer function, against values computed outside the project:
// IEC 61966-2-1's break points and the 8-bit codes every sRGB table gives (linear 0.5 is code 188,
// 0.2158605 is 128, 0.0031308 encodes to 0.04045).
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "image/srgb.h"

namespace obscura::test {
namespace {

TEST(Srgb, EncodesThePublishedValues) {
    EXPECT_DOUBLE_EQ(srgbEncode(0.0), 0.0);
    EXPECT_DOUBLE_EQ(srgbEncode(1.0), 1.0);
    EXPECT_NEAR(srgbEncode(0.0031308), 0.04045, 1e-6); // where the linear segment meets the curve
    EXPECT_NEAR(srgbEncode(0.001), 0.01292, 1e-12);    // the linear segment: 12.92 x
    EXPECT_NEAR(srgbEncode(0.5), 0.7353569830524495, 1e-12);
    EXPECT_EQ(std::lround(255.0 * srgbEncode(0.5)), 188);
    EXPECT_EQ(std::lround(255.0 * srgbEncode(0.2158605)), 128);
    EXPECT_EQ(std::lround(255.0 * srgbEncode(0.18)), 118); // 18 % grey
}

TEST(Srgb, ClampsAndCountsNanAsFarFromEveryValue) {
    EXPECT_DOUBLE_EQ(srgbEncode(-0.5), 0.0);
    EXPECT_DOUBLE_EQ(srgbEncode(7.0), 1.0);
    EXPECT_DOUBLE_EQ(srgbEncode(std::numeric_limits<double>::quiet_NaN()), 1.0);
}

TEST(Srgb, DecodeUndoesEncode) {
    EXPECT_NEAR(srgbDecode(0.04045), 0.0031308, 1e-6);
    EXPECT_NEAR(srgbDecode(128 / 255.0), 0.2158605, 1e-6); // code 128 in the tables
    for (double v = 0.0; v <= 1.0; v += 1.0 / 64) EXPECT_NEAR(srgbDecode(srgbEncode(v)), v, 1e-12) << v;
}

} // namespace
} // namespace obscura::test
