#include "texture_shading.h"

#include <algorithm>

#include "map_reference.h"

namespace obscura::gl_reference {
namespace {

glm::dvec3 unitOr(const glm::dvec3& v, const glm::dvec3& fallback) {
    const double l = glm::length(v);
    return l > 0 ? v / l : fallback;
}

} // namespace

scene::Image shadingTableImage(const scene::TextureShadingExtension& ts) {
    scene::Image img;
    const int n = std::max(ts.tableSize, 1);
    img.width = img.height = uint32_t(n);
    img.rgba32f.reserve(size_t(n) * size_t(n) * 4);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const double s = (i + 0.5) / n, t = (j + 0.5) / n;
            const glm::dvec3 c = ts.model == scene::ShadingModel::Phong
                                     ? reference::phongTable(s, t, glm::dvec3(ts.ambient), glm::dvec3(ts.diffuse),
                                                             glm::dvec3(ts.specular), ts.shininess)
                                     : reference::seeligerTable(s, t, glm::dvec3(ts.ambient), glm::dvec3(ts.diffuse));
            img.rgba32f.insert(img.rgba32f.end(), {float(c.r), float(c.g), float(c.b), 1.0f});
        }
    return img;
}

glm::dvec4 firstLightInEye(const std::vector<scene::Light>& lights, const glm::dmat4& view) {
    if (lights.empty()) return {0, 0, 1, 0};
    const scene::Light& l = lights[0];
    if (l.type == scene::Light::Type::Directional)
        return glm::dvec4(unitOr(glm::dmat3(view) * -glm::dvec3(l.direction), {0, 0, 0}), 0.0);
    return glm::dvec4(glm::dvec3(view * glm::dvec4(glm::dvec3(l.position), 1.0)), 1.0);
}

glm::vec2 textureShadingCoordinates(const glm::dvec3& P, const glm::dvec3& normal, const glm::dvec4& firstLight,
                                    scene::ShadingModel model) {
    const glm::dvec3 N = unitOr(normal, {0, 0, 1});
    const glm::dvec3 L = firstLight.w == 0 ? glm::dvec3(firstLight) : unitOr(glm::dvec3(firstLight) - P, {0, 0, 0});
    const glm::dvec3 V = unitOr(-P, {0, 0, 1});
    const double nDotL = glm::dot(N, L);
    const double s = std::clamp(nDotL, 0.0, 1.0);
    double t;
    if (model == scene::ShadingModel::Phong) {
        const glm::dvec3 R = 2.0 * nDotL * N - L;
        t = nDotL > 0 ? std::clamp(glm::dot(V, R), 0.0, 1.0) : 0.0;
    } else {
        t = std::clamp(glm::dot(N, V), 0.0, 1.0);
    }
    return {float(s), float(t)};
}

} // namespace obscura::gl_reference
