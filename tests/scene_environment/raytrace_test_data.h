#pragma once
// Triangles and rays for the ray tracer's tests, shared by the CPU and GPU suites.
#include <cmath>
#include <random>
#include <vector>

#include "raytrace/bvh.h"

namespace obscura::test {

inline std::vector<raytrace::RtTriangle> randomTriangles(int count, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> pos(-4.0f, 4.0f), off(-0.6f, 0.6f);
    std::vector<raytrace::RtTriangle> out;
    for (int i = 0; i < count; ++i) {
        raytrace::RtTriangle t;
        const glm::vec3 c(pos(rng), pos(rng), pos(rng));
        t.v0 = c + glm::vec3(off(rng), off(rng), off(rng));
        t.v1 = c + glm::vec3(off(rng), off(rng), off(rng));
        t.v2 = c + glm::vec3(off(rng), off(rng), off(rng));
        t.n0 = t.n1 = t.n2 = glm::vec4(glm::normalize(glm::cross(t.v1 - t.v0, t.v2 - t.v0)), 0);
        t.material = i % 3;
        t.node = i % 5;
        out.push_back(t);
    }
    return out;
}

inline std::vector<raytrace::Ray> randomRays(int count, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> pos(-6.0f, 6.0f), dir(-1.0f, 1.0f);
    std::vector<raytrace::Ray> out;
    for (int i = 0; i < count; ++i) {
        raytrace::Ray r;
        r.origin = {pos(rng), pos(rng), pos(rng)};
        const glm::vec3 target(pos(rng) * 0.6f, pos(rng) * 0.6f, pos(rng) * 0.6f);
        r.direction = target - r.origin;                      // not unit: t is in its units
        if (i % 7 == 0) r.direction = {dir(rng), 0.0f, 0.0f}; // axis-parallel rays: zero components
        out.push_back(r);
    }
    return out;
}

// 12 triangles around a shared vertex at (0.3, 0.2, 0), irregular rim, in a tilted plane.
inline std::vector<raytrace::RtTriangle> fanTriangles() {
    const int n = 12;
    const glm::vec3 centre(0.3f, 0.2f, 0.0f);
    std::vector<glm::vec3> rim;
    for (int i = 0; i < n; ++i) {
        const float a = 2.0f * float(M_PI) * (float(i) + 0.13f * float(i % 3)) / float(n);
        const float r = 1.0f + 0.37f * float((i * 7) % 5) / 5.0f;
        rim.push_back(centre + glm::vec3(r * std::cos(a), r * std::sin(a), 0.21f * r * std::cos(a) + 0.05f * r * std::sin(a)));
    }
    std::vector<raytrace::RtTriangle> out;
    for (int i = 0; i < n; ++i) {
        raytrace::RtTriangle t;
        t.v0 = centre;
        t.v1 = rim[size_t(i)];
        t.v2 = rim[size_t((i + 1) % n)];
        t.n0 = t.n1 = t.n2 = glm::vec4(0, 0, 1, 0);
        t.material = 0;
        t.node = 0;
        out.push_back(t);
    }
    return out;
}

// Rays from several origins through the shared vertex and through points on every shared edge
// (the points computed in float, so they fall on either side of the exact edge).
inline std::vector<raytrace::Ray> fanRays() {
    const auto tris = fanTriangles();
    std::vector<glm::vec3> targets{tris[0].v0};
    for (const auto& t : tris)
        for (int k = 1; k < 40; ++k) targets.push_back(t.v0 + (t.v1 - t.v0) * (float(k) / 40.0f));
    const glm::vec3 origins[] = {{0.1f, -0.2f, 3.0f}, {-2.5f, 1.7f, 1.1f}, {1.3f, 0.4f, -2.2f}, {0.3f, 0.2f, 5.0f}};
    std::vector<raytrace::Ray> out;
    for (const auto& o : origins)
        for (const auto& p : targets) {
            raytrace::Ray r;
            r.origin = o;
            r.direction = p - o; // through p at t = 1
            out.push_back(r);
        }
    return out;
}

// A 16 x 16 grid of quads (two triangles each) in a tilted, bumpy surface.
inline glm::vec3 gridPoint(int i, int j) {
    const float x = float(i) * 0.25f - 2.0f, y = float(j) * 0.25f - 2.0f;
    return {x, y, 0.3f * x - 0.2f * y + 0.1f * std::sin(3.0f * x) * std::cos(2.0f * y)};
}

inline std::vector<raytrace::RtTriangle> gridTriangles() {
    std::vector<raytrace::RtTriangle> out;
    for (int j = 0; j < 16; ++j)
        for (int i = 0; i < 16; ++i) {
            const glm::vec3 a = gridPoint(i, j), b = gridPoint(i + 1, j), c = gridPoint(i + 1, j + 1), d = gridPoint(i, j + 1);
            for (auto tri : {std::array<glm::vec3, 3>{a, b, c}, std::array<glm::vec3, 3>{a, c, d}}) {
                raytrace::RtTriangle t;
                t.v0 = tri[0];
                t.v1 = tri[1];
                t.v2 = tri[2];
                t.n0 = t.n1 = t.n2 = glm::vec4(0, 0, 1, 0);
                out.push_back(t);
            }
        }
    return out;
}

inline std::vector<raytrace::Ray> gridEdgeRays() {
    std::vector<raytrace::Ray> out;
    const glm::vec3 origins[] = {{0.05f, 0.1f, 4.0f}, {-3.0f, 2.0f, 2.5f}};
    for (const auto& o : origins)
        for (int j = 1; j < 16; ++j)
            for (int i = 1; i < 16; ++i) {
                const glm::vec3 a = gridPoint(i, j), b = gridPoint(i + 1, j), c = gridPoint(i + 1, j + 1);
                const glm::vec3 targets[] = {a, a + (c - a) * 0.37f, a + (b - a) * 0.61f, a + (gridPoint(i, j + 1) - a) * 0.5f};
                for (const auto& p : targets) {
                    raytrace::Ray r;
                    r.origin = o;
                    r.direction = p - o;
                    out.push_back(r);
                }
            }
    return out;
}

// A heightfield of (n - 1)^2 quads: 2 (n - 1)^2 triangles.
inline std::vector<raytrace::RtTriangle> heightfieldTriangles(int n) {
    std::vector<raytrace::RtTriangle> out;
    out.reserve(size_t(2) * size_t(n - 1) * size_t(n - 1));
    auto p = [n](int i, int j) {
        const float x = 8.0f * float(i) / float(n - 1) - 4.0f, z = 8.0f * float(j) / float(n - 1) - 4.0f;
        return glm::vec3(x, 0.5f * std::sin(2.0f * x) * std::cos(1.5f * z), z);
    };
    for (int j = 0; j + 1 < n; ++j)
        for (int i = 0; i + 1 < n; ++i) {
            raytrace::RtTriangle t;
            t.v0 = p(i, j);
            t.v1 = p(i + 1, j);
            t.v2 = p(i + 1, j + 1);
            out.push_back(t);
            t.v1 = p(i + 1, j + 1);
            t.v2 = p(i, j + 1);
            out.push_back(t);
        }
    return out;
}

} // namespace obscura::test
