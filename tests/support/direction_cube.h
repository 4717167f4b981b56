#pragma once
// Cube faces whose texels encode their own direction, colour = (1 + d) / 2 with d the unit
// direction through the texel centre, from OpenGL 2.1's cube-face table (section 3.8.6, table
// 3.21) written out here, independently of the renderer's cube code: a smooth, asymmetric
// environment in which a wrong face orientation or a wrong lookup direction shows as a wrong
// colour, and whose colour error bounds the direction error (|dc| <= |dd| / 2 per channel).
#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace obscura::test {

// Direction through face coordinates (sc, tc) in [-1, 1] of face +X -X +Y -Y +Z -Z (0..5); sc
// grows with the texel column, tc with the row (row 0 first, as images are uploaded).
inline glm::dvec3 glCubeFaceDirection(int face, double sc, double tc) {
    switch (face) {
    case 0: return {1, -tc, -sc};   // +X: sc = -rz, tc = -ry
    case 1: return {-1, -tc, sc};   // -X: sc = +rz, tc = -ry
    case 2: return {sc, 1, tc};     // +Y: sc = +rx, tc = +rz
    case 3: return {sc, -1, -tc};   // -Y: sc = +rx, tc = -rz
    case 4: return {sc, -tc, 1};    // +Z: sc = +rx, tc = -ry
    default: return {-sc, -tc, -1}; // -Z: sc = -rx, tc = -ry
    }
}

inline glm::dvec3 directionColor(glm::dvec3 d) { return 0.5 + 0.5 * glm::normalize(d); }

// One N x N face, 8-bit (float when `hdr`).
inline scene::Image directionCubeFace(uint32_t size, int face, bool hdr = false) {
    scene::Image img;
    img.width = img.height = size;
    for (uint32_t j = 0; j < size; ++j)
        for (uint32_t i = 0; i < size; ++i) {
            const glm::dvec3 c =
                directionColor(glCubeFaceDirection(face, 2.0 * (i + 0.5) / size - 1.0, 2.0 * (j + 0.5) / size - 1.0));
            if (hdr) {
                img.rgba32f.insert(img.rgba32f.end(), {float(c.r), float(c.g), float(c.b), 1.0f});
            } else {
                for (int k = 0; k < 3; ++k) img.rgba8.push_back(uint8_t(std::lround(255.0 * c[k])));
                img.rgba8.push_back(255);
            }
        }
    return img;
}

} // namespace obscura::test
