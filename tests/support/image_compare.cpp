#include "support/image_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>
#include <cstring>

namespace obscura::test {

std::string outputDir() {
    const char* dir = std::getenv("OBSCURA_TEST_OUTPUT");
    std::string out = dir ? dir : (std::string(OBSCURA_BUILD_DIR) + "/test-output");
    std::filesystem::create_directories(out);
    return out;
}

std::string sourcePath(const std::string& relative) { return std::string(OBSCURA_SOURCE_DIR) + "/" + relative; }

std::string CompareResult::describe() const {
    std::ostringstream s;
    if (!sizeMatches) return "image sizes differ";
    s << "mean error " << meanError << "/255, max " << maxError << "/255, outliers " << outlierShare * 100.0
      << "% , PSNR " << psnr << " dB";
    return s.str();
}

CompareResult compareImages(const Rgba8Image& actual, const Rgba8Image& expected, const CompareTolerance& tol) {
    CompareResult r;
    r.sizeMatches = actual.width == expected.width && actual.height == expected.height &&
                    actual.pixels.size() == expected.pixels.size();
    if (!r.sizeMatches) return r;
    double sum = 0, squared = 0;
    size_t outliers = 0;
    const size_t pixels = size_t(actual.width) * actual.height;
    for (size_t p = 0; p < pixels; ++p) {
        int worst = 0;
        for (int c = 0; c < 4; ++c) {
            const int d = std::abs(int(actual.pixels[p * 4 + c]) - int(expected.pixels[p * 4 + c]));
            sum += d;
            squared += double(d) * d;
            worst = std::max(worst, d);
        }
        r.maxError = std::max(r.maxError, worst);
        outliers += worst > tol.pixelThreshold;
    }
    r.meanError = sum / double(pixels * 4);
    r.outlierShare = double(outliers) / double(pixels);
    const double mse = squared / double(pixels * 4);
    r.psnr = mse > 0 ? 10.0 * std::log10(255.0 * 255.0 / mse) : 99.0;
    r.passed = r.meanError <= tol.meanTolerance && r.outlierShare <= tol.outlierShare;
    return r;
}

Rgba8Image diffImage(const Rgba8Image& a, const Rgba8Image& b) {
    Rgba8Image d{a.width, a.height, std::vector<uint8_t>(a.pixels.size())};
    for (size_t i = 0; i < a.pixels.size() && i < b.pixels.size(); ++i)
        d.pixels[i] = (i % 4 == 3) ? 255 : uint8_t(std::min(255, 8 * std::abs(int(a.pixels[i]) - int(b.pixels[i]))));
    return d;
}

double nonBackgroundShare(const Rgba8Image& image) {
    std::map<uint32_t, size_t> counts;
    const size_t pixels = size_t(image.width) * image.height;
    for (size_t p = 0; p < pixels; ++p) {
        uint32_t key;
        std::memcpy(&key, &image.pixels[p * 4], 4);
        counts[key]++;
    }
    size_t most = 0;
    for (const auto& [k, n] : counts) most = std::max(most, n);
    return pixels ? 1.0 - double(most) / double(pixels) : 0.0;
}

::testing::AssertionResult matchesGolden(const std::string& name, const Rgba8Image& actual, const CompareTolerance& tol) {
    if (nonBackgroundShare(actual) < 0.01)
        return ::testing::AssertionFailure() << name << ": the rendered image is (almost) one flat colour";
    const std::string golden = sourcePath("tests/golden/" + name + ".png");
    const char* update = std::getenv("OBSCURA_UPDATE_GOLDENS");
    if (update && std::string(update) == "1") {
        writePng(golden, actual);
        return ::testing::AssertionSuccess() << "golden " << golden << " regenerated";
    }
    if (!std::filesystem::exists(golden)) {
        writePng(outputDir() + "/" + name + ".actual.png", actual);
        return ::testing::AssertionFailure() << "no golden " << golden
                                             << " (OBSCURA_UPDATE_GOLDENS=1 creates it; review it by eye)";
    }
    const Rgba8Image expected = readPng(golden);
    const CompareResult r = compareImages(actual, expected, tol);
    if (r.passed) return ::testing::AssertionSuccess() << name << ": " << r.describe();
    const std::string base = outputDir() + "/" + name;
    writePng(base + ".actual.png", actual);
    if (r.sizeMatches) writePng(base + ".diff.png", diffImage(actual, expected));
    return ::testing::AssertionFailure() << name << " differs from its golden: " << r.describe() << " (tolerance: mean <= "
                                         << tol.meanTolerance << ", outliers (> " << tol.pixelThreshold << ") <= "
                                         << tol.outlierShare * 100 << "%); wrote " << base << ".actual.png and .diff.png";
}

} // namespace obscura::test
