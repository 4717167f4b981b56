#include "metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace obscura::bench {

ErrorStats compareImages(const std::vector<float>& image, const std::vector<double>& reference, const std::vector<uint8_t>& mask,
                         uint32_t width, uint32_t height, ErrorSpace space) {
    ErrorStats s;
    double sum = 0;
    uint64_t over1 = 0, over3 = 0;
    const size_t n = size_t(width) * height;
    for (size_t p = 0; p < n && p < mask.size(); ++p) {
        if (!mask[p]) continue;
        double worst = 0;
        for (int c = 0; c < 3; ++c) {
            double a = image[p * 4 + size_t(c)], b = reference[p * 3 + size_t(c)];
            // A NaN or Inf pixel is wrong in every space: decided before the display encoding,
            // which would turn it into a finite white.
            const bool finite = std::isfinite(a);
            if (space == ErrorSpace::Display) {
                a = srgbEncode(a);
                b = srgbEncode(b);
            }
            const double d = finite ? std::abs(a - b) : 1e30;
            sum += d * d;
            worst = std::max(worst, d);
        }
        s.maxError = std::max(s.maxError, worst);
        over1 += worst > 1.0 / 255.0;
        over3 += worst > 3.0 / 255.0;
        s.pixels++;
    }
    if (s.pixels) {
        s.rmse = std::sqrt(sum / double(3 * s.pixels));
        s.over1 = double(over1) / double(s.pixels);
        s.over3 = double(over3) / double(s.pixels);
    }
    return s;
}

Spread spreadOf(std::vector<double> v) {
    Spread s;
    if (v.empty()) return s;
    std::sort(v.begin(), v.end());
    auto quantile = [&](double q) {
        const double pos = q * double(v.size() - 1);
        const size_t i = size_t(pos);
        const double f = pos - double(i);
        return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
    };
    s.median = quantile(0.5);
    s.q1 = quantile(0.25);
    s.q3 = quantile(0.75);
    s.min = v.front();
    s.max = v.back();
    return s;
}

std::vector<size_t> paretoFront(const std::vector<PlotPoint>& points) {
    std::vector<size_t> order(points.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        return points[a].x != points[b].x ? points[a].x < points[b].x : points[a].y < points[b].y;
    });
    std::vector<size_t> front;
    double best = std::numeric_limits<double>::infinity();
    for (size_t i : order)
        if (points[i].y < best) {
            front.push_back(i);
            best = points[i].y;
        }
    return front;
}

namespace {
std::string escape(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '<')
            out += "&lt;";
        else if (c == '>')
            out += "&gt;";
        else if (c == '&')
            out += "&amp;";
        else
            out += c;
    }
    return out;
}
std::string num(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.4g", v);
    return b;
}
} // namespace

std::string svgPlot(const std::string& title, const std::string& xLabel, const std::string& yLabel,
                    const std::vector<PlotPoint>& points, bool logX) {
    const double W = 640, H = 420, left = 70, right = 20, top = 36, bottom = 50;
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    auto fx = [&](double x) { return logX ? std::log10(std::max(x, 1e-6)) : x; };
    auto fy = [&](double y) { return std::log10(std::max(y, 1e-7)); };
    for (const auto& p : points) {
        x0 = std::min(x0, fx(p.x));
        x1 = std::max(x1, fx(p.x));
        y0 = std::min(y0, fy(p.y));
        y1 = std::max(y1, fy(p.y));
    }
    if (points.empty()) x0 = y0 = 0, x1 = y1 = 1;
    if (!logX) x0 = std::min(x0, 0.0);
    y0 = std::floor(y0);
    y1 = std::ceil(y1);
    if (y1 <= y0) y1 = y0 + 1;
    if (x1 <= x0) x1 = x0 + 1;
    x1 += (x1 - x0) * 0.05;
    auto px = [&](double x) { return left + (fx(x) - x0) / (x1 - x0) * (W - left - right); };
    auto py = [&](double y) { return H - bottom - (fy(y) - y0) / (y1 - y0) * (H - top - bottom); };
    std::ostringstream o;
    o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
      << "\" font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    o << "<text x=\"" << W / 2 << "\" y=\"20\" text-anchor=\"middle\" font-size=\"14\">" << escape(title) << "</text>\n";
    o << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << W - left - right << "\" height=\"" << H - top - bottom
      << "\" fill=\"none\" stroke=\"#444\"/>\n";
    for (double e = y0; e <= y1 + 1e-9; e += 1) { // decades
        const double y = H - bottom - (e - y0) / (y1 - y0) * (H - top - bottom);
        o << "<line x1=\"" << left << "\" x2=\"" << W - right << "\" y1=\"" << y << "\" y2=\"" << y
          << "\" stroke=\"#ddd\"/><text x=\"" << left - 6 << "\" y=\"" << y + 4 << "\" text-anchor=\"end\">1e" << int(e)
          << "</text>\n";
    }
    for (int i = 0; i <= 5; ++i) {
        const double v = x0 + (x1 - x0) * i / 5.0;
        const double x = left + (v - x0) / (x1 - x0) * (W - left - right);
        o << "<text x=\"" << x << "\" y=\"" << H - bottom + 16 << "\" text-anchor=\"middle\">"
          << num(logX ? std::pow(10.0, v) : v) << "</text>\n";
    }
    o << "<text x=\"" << (left + W - right) / 2 << "\" y=\"" << H - 12 << "\" text-anchor=\"middle\">" << escape(xLabel)
      << "</text>\n<text transform=\"translate(16," << (top + H - bottom) / 2 << ") rotate(-90)\" text-anchor=\"middle\">"
      << escape(yLabel) << " (log)</text>\n";
    const auto front = paretoFront(points);
    if (front.size() > 1) {
        o << "<polyline fill=\"none\" stroke=\"#d33\" stroke-width=\"1.5\" points=\"";
        for (size_t i : front) o << px(points[i].x) << "," << py(points[i].y) << " ";
        o << "\"/>\n";
    }
    for (size_t i = 0; i < points.size(); ++i) {
        const bool onFront = std::find(front.begin(), front.end(), i) != front.end();
        o << "<circle cx=\"" << px(points[i].x) << "\" cy=\"" << py(points[i].y) << "\" r=\"3\" fill=\""
          << (onFront ? "#d33" : "#36c") << "\"><title>" << escape(points[i].label) << "</title></circle>\n";
        if (onFront)
            o << "<text x=\"" << px(points[i].x) + 5 << "\" y=\"" << py(points[i].y) - 5 << "\" font-size=\"9\" fill=\"#a22\">"
              << escape(points[i].label) << "</text>\n";
    }
    o << "<text x=\"" << W - right - 4 << "\" y=\"" << top + 14
      << "\" text-anchor=\"end\" fill=\"#d33\">red: Pareto front</text>\n</svg>\n";
    return o.str();
}

std::string svgSeries(const std::string& title, const std::string& xLabel, const std::string& yLabel,
                      const std::vector<Series>& series) {
    const double W = 640, H = 420, left = 70, right = 150, top = 36, bottom = 50;
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const auto& s : series)
        for (const auto& p : s.points) {
            if (p.x <= 0 || p.y <= 0) continue;
            x0 = std::min(x0, std::log10(p.x));
            x1 = std::max(x1, std::log10(p.x));
            y0 = std::min(y0, std::log10(p.y));
            y1 = std::max(y1, std::log10(p.y));
        }
    if (x0 > x1) x0 = y0 = 0, x1 = y1 = 1;
    x0 = std::floor(x0), x1 = std::ceil(x1), y0 = std::floor(y0), y1 = std::ceil(y1);
    if (x1 <= x0) x1 = x0 + 1;
    if (y1 <= y0) y1 = y0 + 1;
    auto px = [&](double x) { return left + (std::log10(x) - x0) / (x1 - x0) * (W - left - right); };
    auto py = [&](double y) { return H - bottom - (std::log10(y) - y0) / (y1 - y0) * (H - top - bottom); };
    std::ostringstream o;
    o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
      << "\" font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    o << "<text x=\"" << (left + W - right) / 2 << "\" y=\"20\" text-anchor=\"middle\" font-size=\"14\">" << escape(title)
      << "</text>\n";
    o << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << W - left - right << "\" height=\"" << H - top - bottom
      << "\" fill=\"none\" stroke=\"#444\"/>\n";
    for (double e = y0; e <= y1 + 1e-9; e += 1) {
        const double y = py(std::pow(10.0, e));
        o << "<line x1=\"" << left << "\" x2=\"" << W - right << "\" y1=\"" << y << "\" y2=\"" << y
          << "\" stroke=\"#ddd\"/><text x=\"" << left - 6 << "\" y=\"" << y + 4 << "\" text-anchor=\"end\">"
          << num(std::pow(10.0, e)) << "</text>\n";
    }
    for (double e = x0; e <= x1 + 1e-9; e += 1) {
        const double x = px(std::pow(10.0, e));
        o << "<line y1=\"" << top << "\" y2=\"" << H - bottom << "\" x1=\"" << x << "\" x2=\"" << x
          << "\" stroke=\"#eee\"/><text x=\"" << x << "\" y=\"" << H - bottom + 16 << "\" text-anchor=\"middle\">"
          << num(std::pow(10.0, e)) << "</text>\n";
    }
    o << "<text x=\"" << (left + W - right) / 2 << "\" y=\"" << H - 12 << "\" text-anchor=\"middle\">" << escape(xLabel)
      << " (log)</text>\n<text transform=\"translate(16," << (top + H - bottom) / 2 << ") rotate(-90)\" text-anchor=\"middle\">"
      << escape(yLabel) << " (log)</text>\n";
    int row = 0;
    for (const auto& s : series) {
        o << "<polyline fill=\"none\" stroke=\"" << s.colour << "\" stroke-width=\"1.5\" points=\"";
        for (const auto& p : s.points)
            if (p.x > 0 && p.y > 0) o << px(p.x) << "," << py(p.y) << " ";
        o << "\"/>\n";
        for (const auto& p : s.points)
            if (p.x > 0 && p.y > 0)
                o << "<circle cx=\"" << px(p.x) << "\" cy=\"" << py(p.y) << "\" r=\"3\" fill=\"" << s.colour << "\"><title>"
                  << escape(p.label) << "</title></circle>\n";
        o << "<text x=\"" << W - right + 10 << "\" y=\"" << top + 14 + 16 * row++ << "\" fill=\"" << s.colour << "\">"
          << escape(s.name) << "</text>\n";
    }
    o << "</svg>\n";
    return o.str();
}

} // namespace obscura::bench
