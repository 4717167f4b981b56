#include "image/image_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <unordered_map>

#include "util/error.h"

namespace obscura {

namespace {

std::string format(const char* fmt, double a) {
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, a);
    return buf;
}

double parseNumber(const std::string& spec, const std::string& key, std::string value) {
    if (key == "outliers" && !value.empty() && value.back() == '%') value.pop_back();
    try {
        size_t used = 0;
        const double v = std::stod(value, &used);
        if (used != value.size() || !std::isfinite(v) || v < 0) throw std::invalid_argument(value);
        return v;
    } catch (const std::exception&) {
        throw InputError("--tolerance \"" + spec + "\": " + key + "=" + value + " is not a number >= 0");
    }
}

} // namespace

std::string CompareTolerance::describe() const {
    std::string s = "mean <= " + format("%g", meanTolerance) + ", outliers (> " + std::to_string(pixelThreshold) +
                    ") <= " + format("%g", outlierShare * 100.0) + " %";
    if (minPsnr > 0) s += ", PSNR >= " + format("%g", minPsnr) + " dB";
    return s;
}

CompareTolerance parseTolerance(const std::string& spec) {
    CompareTolerance t;
    std::istringstream fields(spec);
    std::string field;
    while (std::getline(fields, field, ',')) {
        if (field.empty()) continue;
        const size_t eq = field.find('=');
        if (eq == std::string::npos)
            throw InputError("--tolerance \"" + spec + "\": \"" + field +
                             "\" is not KEY=VALUE (keys: mean, threshold, outliers, psnr)");
        const std::string key = field.substr(0, eq), value = field.substr(eq + 1);
        const double v = parseNumber(spec, key, value);
        if (key == "mean") {
            if (v > 255) throw InputError("--tolerance \"" + spec + "\": mean=" + value + " is above 255");
            t.meanTolerance = v;
        } else if (key == "threshold") {
            if (v > 255 || v != std::floor(v))
                throw InputError("--tolerance \"" + spec + "\": threshold=" + value + " is not a whole number 0..255");
            t.pixelThreshold = int(v);
        } else if (key == "outliers") {
            if (v > 100) throw InputError("--tolerance \"" + spec + "\": outliers=" + value + " is above 100 %");
            t.outlierShare = v / 100.0;
        } else if (key == "psnr") {
            t.minPsnr = v;
        } else {
            throw InputError("--tolerance \"" + spec + "\": unknown key \"" + key + "\" (keys: mean, threshold, outliers, psnr)");
        }
    }
    return t;
}

std::string CompareResult::describe() const {
    if (!sizeMatches)
        return "image sizes differ: " + std::to_string(actualWidth) + "x" + std::to_string(actualHeight) + " rendered, " +
               std::to_string(expectedWidth) + "x" + std::to_string(expectedHeight) + " expected";
    return "mean " + format("%.3f", meanError) + "/255, outliers " + format("%.3f", outlierShare * 100.0) + " %, PSNR " +
           format("%.1f", psnr) + " dB, max " + std::to_string(maxError) + "/255";
}

std::string CompareResult::explain(const CompareTolerance& t) const {
    std::string s = describe();
    if (!sizeMatches) return s;
    std::vector<std::string> over;
    if (meanError > t.meanTolerance) over.push_back("mean above " + format("%g", t.meanTolerance));
    if (outlierShare > t.outlierShare)
        over.push_back("outliers (> " + std::to_string(t.pixelThreshold) + ") above " + format("%g", t.outlierShare * 100.0) +
                       " %");
    if (t.minPsnr > 0 && psnr < t.minPsnr) over.push_back("PSNR below " + format("%g", t.minPsnr) + " dB");
    if (over.empty()) return s;
    s += " (";
    for (size_t i = 0; i < over.size(); ++i) s += (i ? "; " : "") + over[i];
    return s + ")";
}

CompareResult compareImages(const Rgba8Image& actual, const Rgba8Image& expected, const CompareTolerance& tol) {
    CompareResult r;
    r.actualWidth = actual.width;
    r.actualHeight = actual.height;
    r.expectedWidth = expected.width;
    r.expectedHeight = expected.height;
    r.sizeMatches = actual.width == expected.width && actual.height == expected.height &&
                    actual.pixels.size() == expected.pixels.size() &&
                    actual.pixels.size() == size_t(actual.width) * actual.height * 4;
    if (!r.sizeMatches || actual.pixels.empty()) {
        r.sizeMatches = r.sizeMatches && !actual.pixels.empty();
        return r;
    }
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
    r.passed = r.meanError <= tol.meanTolerance && r.outlierShare <= tol.outlierShare && r.psnr >= tol.minPsnr;
    return r;
}

Rgba8Image diffImage(const Rgba8Image& actual, const Rgba8Image& expected) {
    Rgba8Image d{actual.width, actual.height, std::vector<uint8_t>(size_t(actual.width) * actual.height * 4, 255)};
    for (uint32_t y = 0; y < actual.height; ++y)
        for (uint32_t x = 0; x < actual.width; ++x) {
            uint8_t* out = &d.pixels[(size_t(y) * actual.width + x) * 4];
            if (x >= expected.width || y >= expected.height) {
                out[0] = 255, out[1] = 0, out[2] = 255;
                continue;
            }
            const uint8_t* a = &actual.pixels[(size_t(y) * actual.width + x) * 4];
            const uint8_t* e = &expected.pixels[(size_t(y) * expected.width + x) * 4];
            for (int c = 0; c < 3; ++c) out[c] = uint8_t(std::min(255, 8 * std::abs(int(a[c]) - int(e[c]))));
        }
    return d;
}

double nonBackgroundShare(const Rgba8Image& image) {
    std::unordered_map<uint32_t, size_t> counts;
    const size_t pixels = size_t(image.width) * image.height;
    size_t most = 0;
    for (size_t p = 0; p < pixels; ++p) {
        uint32_t key;
        std::memcpy(&key, &image.pixels[p * 4], 4);
        most = std::max(most, ++counts[key]);
    }
    return pixels ? 1.0 - double(most) / double(pixels) : 0.0;
}

Rgba8Image contextDiffImage(const Rgba8Image& actual, const Rgba8Image& expected, int pixelThreshold) {
    Rgba8Image out;
    out.width = actual.width;
    out.height = actual.height;
    out.pixels.assign(size_t(actual.width) * actual.height * 4, 255);
    for (uint32_t y = 0; y < actual.height; ++y) {
        for (uint32_t x = 0; x < actual.width; ++x) {
            uint8_t* o = &out.pixels[(size_t(y) * actual.width + x) * 4];
            if (x >= expected.width || y >= expected.height) {
                o[0] = 255, o[1] = 0, o[2] = 255;
                continue;
            }
            const uint8_t* a = &actual.pixels[(size_t(y) * actual.width + x) * 4];
            const uint8_t* e = &expected.pixels[(size_t(y) * expected.width + x) * 4];
            int d = 0;
            for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(int(a[c]) - int(e[c])));
            // Rec. 709 luma of the expected pixel, faded into the middle greys.
            const double luma = 0.2126 * e[0] + 0.7152 * e[1] + 0.0722 * e[2];
            const double grey = 96.0 + luma * (89.0 / 255.0);
            const double mark[3] = {255, d > pixelThreshold ? 32.0 : 176.0, 32};
            const double t = d == 0 ? 0.0 : d > pixelThreshold ? 0.55 + 0.45 * std::min(1.0, d / 64.0) : 0.45;
            for (int c = 0; c < 3; ++c) o[c] = uint8_t(std::lround(grey * (1 - t) + mark[c] * t));
        }
    }
    return out;
}

} // namespace obscura
