#pragma once
// The bench's arithmetic, kept free of Vulkan so tests/bench can check it: image error against
// a double-precision reference, medians and spreads of timings, the Pareto front.
#include <cstdint>
#include <string>
#include <vector>

#include "image/srgb.h" // srgbEncode

namespace obscura::bench {

// Display: both sides clamped to [0, 1] and sRGB-encoded, as the 8-bit PNG would hold them (the
// thresholds 1/255 and 3/255 are then 8-bit steps). Raw: the values as they are (normals).
enum class ErrorSpace { Display, Raw };

struct ErrorStats {
    double rmse = 0;     // over every compared channel (R, G, B)
    double maxError = 0; // largest channel difference
    double over1 = 0;    // share of compared pixels with some channel off by more than 1/255
    double over3 = 0;    // ... more than 3/255
    uint64_t pixels = 0; // pixels compared
};

// image: RGBA floats, row 0 first (FrameRenderer::readFloat); reference: RGB doubles; mask: one byte a
// pixel, nonzero = compare. Pixels outside the mask are ignored; an empty mask compares none.
ErrorStats compareImages(const std::vector<float>& image, const std::vector<double>& reference, const std::vector<uint8_t>& mask,
                         uint32_t width, uint32_t height, ErrorSpace space);

struct Spread {
    double median = 0, q1 = 0, q3 = 0, min = 0, max = 0;
    double iqr() const { return q3 - q1; }
};
Spread spreadOf(std::vector<double> values); // linear-interpolated quartiles; empty: all 0

struct PlotPoint {
    double x = 0, y = 0; // x: time (ms), y: error (RMSE)
    std::string label;
};
// Indices of the points no other point beats in both x and y (lower is better), by rising x.
std::vector<size_t> paretoFront(const std::vector<PlotPoint>& points);

// A small hand-written SVG: x linear (time), y logarithmic (error), front joined and ringed.
std::string svgPlot(const std::string& title, const std::string& xLabel, const std::string& yLabel,
                    const std::vector<PlotPoint>& points, bool logX = false);

struct Series {
    std::string name, colour;
    std::vector<PlotPoint> points;
};
// Cost plot: several series, both axes logarithmic (a straight line of slope 1 is linear cost).
std::string svgSeries(const std::string& title, const std::string& xLabel, const std::string& yLabel,
                      const std::vector<Series>& series);

} // namespace obscura::bench
