#pragma once
// OBSCURA_texture_shading per fragment and per vertex, from docs/scene-format.md alone: s = N.L and t = V.R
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

// s and t of the contract at a point with unit normal N, unit direction to the eye V and unit
// direction to the light L, clamped to [0, 1].
inline glm::dvec2 textureShadingCoordinates(const scene::TextureShadingExtension& ts, glm::dvec3 N, glm::dvec3 V, glm::dvec3 L) {
    const double NL = glm::dot(N, L);
    const double sc = std::clamp(NL, 0.0, 1.0);
    const double tc = ts.model == scene::ShadingModel::Phong
                          ? (NL > 0 ? std::clamp(glm::dot(V, 2.0 * NL * N - L), 0.0, 1.0) : 0.0)
                          : std::clamp(glm::dot(N, V), 0.0, 1.0);
    return {sc, tc};
}

// The colour range of the table looked up at (s, t).
inline ColorRange textureShadingLookupRange(const scene::TextureShadingExtension& ts, const PlannedShadingTable& table,
                                            glm::dvec2 st) {
    return tableLookupRange(st.x, st.y, int(table.size), tableQuantum(table.format),
                            [&](double s, double t) { return textureShadingTable(ts, s, t); });
}

// The colour range at one grid point evaluated per fragment, the light towards unit eye-space
// direction L: s and t from the interpolated normal, normalised.
inline ColorRange textureShadingRange(const scene::TextureShadingExtension& ts, const PlannedShadingTable& table, glm::dvec3 L,
                                      const GridPoint& g) {
    const glm::dvec3 N = unitOr(g.normal, {0, 0, 1}), V = unitOr(-g.eyePosition, {0, 0, 1});
    return textureShadingLookupRange(ts, table, textureShadingCoordinates(ts, N, V, L));
}

// The same evaluated per vertex ("evaluate": "vertex"): s and t computed at the triangle's three
// vertices (their normals and eye positions), clamped there, then interpolated with the
// rasteriser's weights, as glTexCoord values would be. `vertexEyePosition` maps a vertex index to
// its eye-space position.
template <class EyePositionOf>
inline ColorRange textureShadingRangePerVertex(const scene::TextureShadingExtension& ts, const PlannedShadingTable& table,
                                               glm::dvec3 L, const scene::Primitive& p, const GridPoint& g,
                                               const EyePositionOf& vertexEyePosition) {
    glm::dvec2 st(0);
    for (int k = 0; k < 3; ++k) {
        const size_t v = g.vertex[k];
        const glm::dvec3 N = unitOr(glm::dvec3(p.vertices[v].normal), {0, 0, 1});
        const glm::dvec3 V = unitOr(-vertexEyePosition(v), {0, 0, 1});
        st += g.weight[k] * textureShadingCoordinates(ts, N, V, L);
    }
    return textureShadingLookupRange(ts, table, st);
}

} // namespace obscura::test
