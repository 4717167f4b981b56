#pragma once
// A double-precision CPU reference for the scenes of effect_scenes.h (one flat grid() primitive,
// translated, seen by an unrotated camera looking down -Z): per pixel, the ray through the pixel
// centre meets the grid's plane, the vertex normals are interpolated over the triangle hit (as
// the rasteriser interpolates them, perspective-correct), and a shading function written from
// docs/scene-format.md's formulas gives the colour. Nothing here comes from the renderer.
//
// Bound, from the method: lavapipe snaps vertices to 1/256 pixel (subPixelPrecisionBits 8), so
// the interpolated normal and position are those of a point up to about 1/512 pixel away from
// the centre. Each pixel's reference is therefore an interval: the minimum and maximum of the
// shading over a 3 x 3 set of points +-1/256 pixel around the centre (twice the snapping), which
// the rendered value must fall in, widened by the float rounding the caller states.
#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "image/image_io.h"
#include "scene/scene.h"

namespace obscura::test {

// What the fragment shader sees at one point of the grid, in eye space.
struct GridPoint {
    glm::dvec3 eyePosition;
    glm::dvec3 normal; // interpolated, not normalised
    glm::dvec2 uv;
    // The triangle hit: its three vertices (indices into the primitive's vertices) and the
    // barycentric weights the rasteriser interpolates their attributes with.
    size_t vertex[3] = {0, 0, 0};
    double weight[3] = {0, 0, 0};
};

// The grid point seen through image point (px, py) (pixels, row 0 at the top), or none where
// the ray misses the grid or lands within `margin` (in UV units) of its border.
inline std::optional<GridPoint> gridPointAt(const scene::Scene& s, int n, double px, double py, uint32_t width, uint32_t height,
                                            double margin) {
    const scene::Camera& cam = s.cameras.at(0);
    const glm::dvec3 camPos(glm::dvec4(cam.world[3]));
    const glm::dvec3 objPos(glm::dvec4(s.instances.at(0).world[3]));
    const double aspect = double(width) / double(height);
    const double ndcX = 2.0 * px / width - 1.0, ndcY = 1.0 - 2.0 * py / height; // y up
    glm::dvec3 origin, direction;
    if (cam.type == scene::Camera::Type::Orthographic) {
        origin = glm::dvec3(ndcX * cam.ymag * aspect, ndcY * cam.ymag, 0.0);
        direction = {0, 0, -1};
    } else {
        const double h = std::tan(double(cam.yfov) * 0.5);
        origin = glm::dvec3(0);
        direction = {ndcX * h * aspect, ndcY * h, -1.0};
    }
    // Eye space = world - camera (no rotation); the grid's plane is z = objPos.z in the world.
    const glm::dvec3 objEye = objPos - camPos; // exact in double for the offsets used here
    const double tHit = (objEye.z - origin.z) / direction.z;
    const glm::dvec3 eye = origin + tHit * direction;
    const glm::dvec3 local = eye - objEye;
    const double u = local.x + 0.5, v = 0.5 - local.y;
    if (u < margin || u > 1.0 - margin || v < margin || v > 1.0 - margin) return std::nullopt;
    const scene::Primitive& p = s.meshes.at(0).primitives.at(0);
    const int i = std::clamp(int(u * n), 0, n - 1), j = std::clamp(int(v * n), 0, n - 1);
    const double fu = u * n - i, fv = v * n - j;
    auto index = [&](int ci, int cj) { return size_t(cj * (n + 1) + ci); };
    // grid() splits each cell into (a, c, b) and (b, c, d): a = (i, j), b = (i+1, j), c = (i, j+1).
    GridPoint g{eye, glm::dvec3(0), {u, v}};
    const size_t b = index(i + 1, j), c = index(i, j + 1);
    if (fu + fv <= 1.0) {
        g.vertex[0] = index(i, j), g.vertex[1] = b, g.vertex[2] = c;
        g.weight[0] = 1.0 - fu - fv, g.weight[1] = fu, g.weight[2] = fv;
    } else {
        g.vertex[0] = index(i + 1, j + 1), g.vertex[1] = b, g.vertex[2] = c;
        g.weight[0] = fu + fv - 1.0, g.weight[1] = 1.0 - fv, g.weight[2] = 1.0 - fu;
    }
    for (int k = 0; k < 3; ++k) g.normal += g.weight[k] * glm::dvec3(p.vertices[g.vertex[k]].normal);
    return g;
}

// common_math.glsl's documented safeNormalize contract: zero or unnormalisable gives the fallback.
inline glm::dvec3 unitOr(glm::dvec3 v, glm::dvec3 fallback) {
    const double l = glm::length(v);
    return l > 1e-30 && std::isfinite(l) ? v / l : fallback;
}

// A colour known to lie in [lo, hi] per channel (a point value has lo = hi).
struct ColorRange {
    glm::dvec3 lo, hi;
    ColorRange(glm::dvec3 v) : lo(v), hi(v) {}
    ColorRange(glm::dvec3 l, glm::dvec3 h) : lo(l), hi(h) {}
};

// A lookup table of size N x N holding f at texel centres (texel (i, j) at s = (i+0.5)/N,
// t = (j+0.5)/N, docs/scene-format.md), sampled with clamp-to-edge and linear filtering: the
// value read at (s, t) is a convex combination of the 2 x 2 texels around it, so it lies
// between their least and greatest f; each texel stored with `quantum` rounding (0.5/255 for
// 8-bit UNORM, 0 for float) widens that.
inline ColorRange tableLookupRange(double s, double t, int N, double quantum,
                                   const std::function<glm::dvec3(double, double)>& f) {
    const double x = s * N - 0.5, y = t * N - 0.5;
    const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
    glm::dvec3 lo(1e300), hi(-1e300);
    for (int j : {y0, y0 + 1})
        for (int i : {x0, x0 + 1}) {
            const int ci = std::clamp(i, 0, N - 1), cj = std::clamp(j, 0, N - 1);
            const glm::dvec3 c = f((ci + 0.5) / N, (cj + 0.5) / N);
            lo = glm::min(lo, c);
            hi = glm::max(hi, c);
        }
    return {lo - quantum, hi + quantum};
}

struct IntervalCheck {
    size_t checked = 0, outside = 0, nonFinite = 0;
    double worstExcess = 0; // how far the worst pixel lies outside its interval (linear units)
    std::string firstOutside;
    bool passed() const { return outside == 0 && nonFinite == 0 && checked > 0; }
    std::string describe() const {
        return std::to_string(checked) + " pixels checked, " + std::to_string(outside) +
               " outside their reference interval (worst by " + std::to_string(worstExcess) + "), " + std::to_string(nonFinite) +
               " non-finite" + (firstOutside.empty() ? "" : "; first: " + firstOutside);
    }
};

// Compares RGB of every pixel whose 3 x 3 jitter points all land on the grid (away from its
// border by `margin` UV) with the interval of `shade` over those points, widened by
// `tolerance(lo, hi)` (the float rounding of the shading, stated by the caller).
inline IntervalCheck checkAgainstGrid(const RgbaFloatImage& image, const scene::Scene& s, int n, double margin,
                                      const std::function<ColorRange(const GridPoint&)>& shade,
                                      const std::function<double(double lo, double hi)>& tolerance) {
    IntervalCheck out;
    constexpr double kJitter = 1.0 / 256.0;
    for (uint32_t y = 0; y < image.height; ++y)
        for (uint32_t x = 0; x < image.width; ++x) {
            glm::dvec3 lo(1e300), hi(-1e300);
            bool all = true;
            for (int a = -1; a <= 1 && all; ++a)
                for (int b = -1; b <= 1 && all; ++b) {
                    const auto gp =
                        gridPointAt(s, n, x + 0.5 + a * kJitter, y + 0.5 + b * kJitter, image.width, image.height, margin);
                    if (!gp) {
                        all = false;
                        break;
                    }
                    const ColorRange c = shade(*gp);
                    lo = glm::min(lo, c.lo);
                    hi = glm::max(hi, c.hi);
                }
            if (!all) continue;
            out.checked++;
            const float* px = &image.pixels[(size_t(y) * image.width + x) * 4];
            bool bad = false;
            double excess = 0;
            for (int c = 0; c < 3; ++c) {
                if (!std::isfinite(px[c])) {
                    out.nonFinite++;
                    bad = true;
                    excess = 1e30;
                    continue;
                }
                const double tol = tolerance(lo[c], hi[c]);
                const double e = std::max(lo[c] - tol - px[c], px[c] - hi[c] - tol);
                if (e > 0) {
                    bad = true;
                    excess = std::max(excess, e);
                }
            }
            if (bad) {
                if (out.outside == 0)
                    out.firstOutside = "pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") = (" +
                                       std::to_string(px[0]) + ", " + std::to_string(px[1]) + ", " + std::to_string(px[2]) +
                                       "), reference red in [" + std::to_string(lo[0]) + ", " + std::to_string(hi[0]) + "]";
                out.outside++;
                out.worstExcess = std::max(out.worstExcess, excess);
            }
        }
    return out;
}

} // namespace obscura::test
