#pragma once
// OBSCURA_texture_shading per fragment, from docs/scene-format.md alone: s = N.L and t = V.R
// (Phong; 0 where N.L <= 0, as no highlight faces away from the light) or t = N.V (Seeliger),
// clamped to [0, 1], then the table of C(s, t) looked up as the contract samples it
// (tests/effects/grid_reference.h, tableLookupRange).
#include <algorithm>
#include <cmath>

#include "effects/grid_reference.h"
#include "render/render_plan.h"
#include "scene/obscura_extensions.h"

namespace obscura::test {

// The table's C(s, t) for `ts`.
inline glm::dvec3 textureShadingTable(const scene::TextureShadingExtension& ts, double s, double t) {
    const glm::dvec3 a(ts.ambient), d(ts.diffuse), sp(ts.specular);
    if (ts.model == scene::ShadingModel::Phong)
        return a + d * s + sp * (ts.shininess == 0.0f ? 1.0 : std::pow(t, double(ts.shininess))); // t^0 = 1, 0^0 too
    return s + t > 0 ? a + d * (s / (s + t)) : a;
}

// Texel rounding of a table stored in `format`.
inline double tableQuantum(scene::MapFormat format) {
    return format == scene::MapFormat::RGBA8 ? 0.5 / 255.0 : format == scene::MapFormat::RGBA16F ? 2e-3 : 1e-6;
}

// The colour range at one grid point, the light towards unit eye-space direction L.
inline ColorRange textureShadingRange(const scene::TextureShadingExtension& ts, const PlannedLut& lut, glm::dvec3 L,
                                      const GridPoint& g) {
    const glm::dvec3 N = unitOr(g.normal, {0, 0, 1}), V = unitOr(-g.eyePosition, {0, 0, 1});
    const double NL = glm::dot(N, L);
    const double sc = std::clamp(NL, 0.0, 1.0);
    const double tc = ts.model == scene::ShadingModel::Phong
                          ? (NL > 0 ? std::clamp(glm::dot(V, 2.0 * NL * N - L), 0.0, 1.0) : 0.0)
                          : std::clamp(glm::dot(N, V), 0.0, 1.0);
    return tableLookupRange(sc, tc, int(lut.size), tableQuantum(lut.format),
                            [&](double s, double t) { return textureShadingTable(ts, s, t); });
}

} // namespace obscura::test
