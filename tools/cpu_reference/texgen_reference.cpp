#include "texgen_reference.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <stdexcept>

namespace obscura::texgen {
glm::dvec3 safeNormalize(glm::dvec3 v, glm::dvec3 fallback) {
    const double m = std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
    if (!(m >= double(FLT_MIN)) || std::isinf(m) || std::isnan(m)) return fallback;
    v /= m;
    return v / std::sqrt(glm::dot(v, v));
}

glm::dvec3 unitNormal(glm::dvec3 n) { return safeNormalize(n, {0.0, 0.0, 1.0}); }

glm::dvec3 eyeDirection(glm::dvec4 e) {
    const glm::dvec3 p = e.w != 0.0 ? glm::dvec3(e) / e.w : glm::dvec3(e);
    return safeNormalize(p, {0.0, 0.0, -1.0});
}

glm::dvec3 reflection(glm::dvec3 u, glm::dvec3 n) { return u - 2.0 * n * glm::dot(n, u); }

double sphereMapM(glm::dvec3 r) { return 2.0 * std::sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0)); }

glm::dvec2 sphereMap(glm::dvec3 r) {
    const double m2 = r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0);
    glm::dvec2 st;
    if (m2 > kSphereMapM2Limit) {
        st = glm::dvec2(r) / (2.0 * std::sqrt(m2)) + 0.5;
    } else {
        // Every rim point of the disc stands for r = (0, 0, -1): take the one along (rx, ry).
        const double l = std::hypot(r.x, r.y);
        const glm::dvec2 d = l > kRimDirectionLimit ? glm::dvec2(r) / l : glm::dvec2(1.0, 0.0);
        st = 0.5 + 0.5 * d;
    }
    return glm::clamp(st, 0.0, 1.0);
}

glm::dvec4 eyePlane(glm::dvec4 plane, const glm::dmat4& m) {
    const double det = glm::determinant(m);
    if (!std::isfinite(det) || std::fabs(det) <= 1e-300)
        throw std::domain_error("eyePlane: the modelview in force when the eye plane was given is not invertible");
    return plane * glm::inverse(m); // the row vector p times M^-1
}

double generateCoordinate(TexgenMode mode, int component, const glm::dvec4& plane, const TexgenVertex& v) {
    switch (mode) {
    case TexgenMode::ObjectLinear: return glm::dot(plane, v.objectPosition);
    case TexgenMode::EyeLinear: return glm::dot(plane, v.eyePosition);
    case TexgenMode::SphereMap:
        if (component > 1) throw std::invalid_argument("SPHERE_MAP generates s and t only");
        return sphereMap(reflection(eyeDirection(v.eyePosition), unitNormal(v.eyeNormal)))[component];
    case TexgenMode::ReflectionMap:
        if (component > 2) throw std::invalid_argument("REFLECTION_MAP generates s, t and r only");
        return reflection(eyeDirection(v.eyePosition), unitNormal(v.eyeNormal))[component];
    case TexgenMode::NormalMap:
        if (component > 2) throw std::invalid_argument("NORMAL_MAP generates s, t and r only");
        return unitNormal(v.eyeNormal)[component];
    case TexgenMode::None: break;
    }
    // Not generated: s, t from TEXCOORD_0, r = 0, q = 1 (GL's current texture coordinate).
    return component < 2 ? v.texcoord[component] : component == 2 ? 0.0 : 1.0;
}

glm::dvec4 generate(const TexgenModes& modes, const TexgenPlanes& planes, const TexgenVertex& v) {
    glm::dvec4 out;
    for (int c = 0; c < 4; ++c) out[c] = generateCoordinate(modes.mode[size_t(c)], c, planes[size_t(c)], v);
    return out;
}

glm::dvec2 project(glm::dvec4 tc) {
    const double q = std::fabs(tc.w) < kProjectQLimit ? (tc.w < 0.0 ? -kProjectQLimit : kProjectQLimit) : tc.w;
    return glm::clamp(glm::dvec2(tc) / q, glm::dvec2(-kProjectClamp), glm::dvec2(kProjectClamp));
}

glm::dvec3 cubeDirection(glm::dvec4 tc) { return tc.w < 0.0 ? -glm::dvec3(tc) : glm::dvec3(tc); }

} // namespace obscura::texgen
