// obscura-bench's error computation (tools/bench/metrics.h) on images whose error is known by
// construction, and its medians and Pareto front: the figures in the bench report are only as
// good as this arithmetic.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "metrics.h"

namespace obscura::bench {
namespace {

std::vector<float> flatImage(uint32_t n, float v) {
    std::vector<float> img(size_t(n) * 4, v);
    for (uint32_t p = 0; p < n; ++p) img[p * 4 + 3] = 1.0f;
    return img;
}

TEST(BenchErrorMetrics, RawErrorOfOneOffChannelIsExact) {
    // 4 pixels at 0.5; the reference differs by 0.1 in one channel of one pixel.
    const auto image = flatImage(4, 0.5f);
    std::vector<double> ref(12, 0.5);
    ref[1 * 3 + 0] = 0.6;
    const std::vector<uint8_t> mask(4, 1);
    const ErrorStats s = compareImages(image, ref, mask, 4, 1, ErrorSpace::Raw);
    EXPECT_EQ(s.pixels, 4u);
    EXPECT_NEAR(s.rmse, std::sqrt(0.01 / 12.0), 1e-7);
    EXPECT_NEAR(s.maxError, 0.1, 1e-7);
    EXPECT_DOUBLE_EQ(s.over1, 0.25);
    EXPECT_DOUBLE_EQ(s.over3, 0.25);
}

TEST(BenchErrorMetrics, ThresholdsCountPixelsNotChannels) {
    // Pixel 0: 2/255 off in all channels (over 1/255, not 3/255); pixel 1: 4/255 in one channel.
    const auto image = flatImage(2, 0.25f);
    std::vector<double> ref(6, 0.25);
    for (int c = 0; c < 3; ++c) ref[size_t(c)] += 2.0 / 255.0;
    ref[3] += 4.0 / 255.0;
    const ErrorStats s = compareImages(image, ref, {1, 1}, 2, 1, ErrorSpace::Raw);
    EXPECT_DOUBLE_EQ(s.over1, 1.0);
    EXPECT_DOUBLE_EQ(s.over3, 0.5);
    EXPECT_NEAR(s.maxError, 4.0 / 255.0, 1e-7);
    EXPECT_NEAR(s.rmse, std::sqrt((3 * std::pow(2.0 / 255.0, 2) + std::pow(4.0 / 255.0, 2)) / 6.0), 1e-7);
}

TEST(BenchErrorMetrics, MaskedPixelsAreIgnored) {
    const auto image = flatImage(3, 0.0f);
    std::vector<double> ref(9, 0.0);
    ref[0] = ref[1] = ref[2] = 1.0; // pixel 0 is completely wrong but masked out
    const ErrorStats s = compareImages(image, ref, {0, 1, 1}, 3, 1, ErrorSpace::Raw);
    EXPECT_EQ(s.pixels, 2u);
    EXPECT_DOUBLE_EQ(s.rmse, 0.0);
    EXPECT_DOUBLE_EQ(s.maxError, 0.0);
    const ErrorStats none = compareImages(image, ref, {0, 0, 0}, 3, 1, ErrorSpace::Raw);
    EXPECT_EQ(none.pixels, 0u);
    EXPECT_DOUBLE_EQ(none.rmse, 0.0);
}

TEST(BenchErrorMetrics, DisplaySpaceClampsAndEncodesBothSides) {
    EXPECT_NEAR(srgbEncode(0.5), 0.735357, 1e-6);
    EXPECT_DOUBLE_EQ(srgbEncode(2.0), 1.0);
    EXPECT_DOUBLE_EQ(srgbEncode(-1.0), 0.0);
    // An HDR 10 against 1: equal on display. Linear 0.5 against 0.25: |0.7354 - 0.5371|.
    auto image = flatImage(2, 10.0f);
    image[4] = image[5] = image[6] = 0.5f;
    std::vector<double> ref = {1, 1, 1, 0.25, 0.25, 0.25};
    const ErrorStats s = compareImages(image, ref, {1, 1}, 2, 1, ErrorSpace::Display);
    const double d = srgbEncode(0.5) - srgbEncode(0.25);
    EXPECT_NEAR(s.maxError, d, 1e-7);
    EXPECT_NEAR(s.rmse, std::sqrt(3 * d * d / 6.0), 1e-7);
    EXPECT_DOUBLE_EQ(s.over3, 0.5);
}

TEST(BenchErrorMetrics, NonFiniteRenderedValuesCountAsWrong) {
    auto image = flatImage(1, 0.5f);
    image[0] = std::nanf("");
    const ErrorStats s = compareImages(image, {0.5, 0.5, 0.5}, {1}, 1, 1, ErrorSpace::Raw);
    EXPECT_GT(s.maxError, 1.0);
    EXPECT_DOUBLE_EQ(s.over3, 1.0);
}

TEST(BenchErrorMetrics, NonFiniteRenderedValuesCountAsWrongInDisplaySpace) {
    // The display encoding clamps, and would turn NaN and +Inf into white: against a white (or
    // over-bright) reference they must still count as wrong, with every other channel exact.
    for (float bad : {std::nanf(""), std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity()}) {
        auto image = flatImage(2, 1.0f);
        image[4] = bad; // pixel 1, red
        const ErrorStats s = compareImages(image, {1, 1, 1, 1, 1, 1}, {1, 1}, 2, 1, ErrorSpace::Display);
        EXPECT_GT(s.maxError, 1.0) << bad;
        EXPECT_DOUBLE_EQ(s.over1, 0.5) << bad;
        EXPECT_DOUBLE_EQ(s.over3, 0.5) << bad;
    }
    // A finite over-bright value against white is right on the display (the clamp is intended).
    auto image = flatImage(1, 4.0f);
    EXPECT_DOUBLE_EQ(compareImages(image, {1, 1, 1}, {1}, 1, 1, ErrorSpace::Display).maxError, 0.0);
}

TEST(BenchSpread, MedianAndQuartiles) {
    const Spread s = spreadOf({5, 1, 4, 2, 3});
    EXPECT_DOUBLE_EQ(s.median, 3);
    EXPECT_DOUBLE_EQ(s.q1, 2);
    EXPECT_DOUBLE_EQ(s.q3, 4);
    EXPECT_DOUBLE_EQ(s.min, 1);
    EXPECT_DOUBLE_EQ(s.max, 5);
    EXPECT_DOUBLE_EQ(spreadOf({1, 2, 3, 4}).median, 2.5);
    EXPECT_DOUBLE_EQ(spreadOf({}).median, 0);
}

TEST(BenchPareto, FrontHoldsOnlyUnbeatenSettings) {
    // (time, error): b beats c in both; a is fastest; d is most accurate.
    const std::vector<PlotPoint> pts = {{1, 0.5, "a"}, {2, 0.1, "b"}, {3, 0.2, "c"}, {5, 0.01, "d"}, {4, 0.1, "e"}};
    const auto front = paretoFront(pts);
    ASSERT_EQ(front.size(), 3u);
    EXPECT_EQ(pts[front[0]].label, "a");
    EXPECT_EQ(pts[front[1]].label, "b");
    EXPECT_EQ(pts[front[2]].label, "d");
    const std::string svg = svgPlot("t", "x", "y", pts);
    EXPECT_NE(svg.find("<svg"), std::string::npos);
    EXPECT_NE(svg.find("Pareto"), std::string::npos);
}

} // namespace
} // namespace obscura::bench
