#include "support/test_meshes.h"

#include <cmath>

namespace obscura::test {

scene::Primitive finishPrimitive(scene::Primitive p) {
    p.boundsMin = glm::vec3(1e30f);
    p.boundsMax = glm::vec3(-1e30f);
    for (const auto& v : p.vertices) {
        p.boundsMin = glm::min(p.boundsMin, v.position);
        p.boundsMax = glm::max(p.boundsMax, v.position);
    }
    p.hasTexcoords = true;
    return p;
}

scene::Primitive uvSphere(float radius, int slices, int stacks) {
    scene::Primitive p;
    for (int j = 0; j <= stacks; ++j)
        for (int i = 0; i <= slices; ++i) {
            const float theta = float(M_PI) * float(j) / float(stacks); // from +y down
            const float phi = 2.0f * float(M_PI) * float(i) / float(slices);
            const glm::vec3 n(std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi));
            p.vertices.push_back({n * radius, n, {float(i) / float(slices), float(j) / float(stacks)}});
        }
    for (int j = 0; j < stacks; ++j)
        for (int i = 0; i < slices; ++i) {
            const uint32_t a = uint32_t(j * (slices + 1) + i), b = a + 1, c = a + uint32_t(slices + 1), d = c + 1;
            p.indices.insert(p.indices.end(), {a, c, b, b, c, d});
        }
    return finishPrimitive(p);
}

scene::Primitive gridQuad(glm::vec3 origin, glm::vec3 edgeU, glm::vec3 edgeV, int cells) {
    scene::Primitive p;
    const glm::vec3 n = glm::normalize(glm::cross(edgeU, edgeV));
    for (int j = 0; j <= cells; ++j)
        for (int i = 0; i <= cells; ++i) {
            const float u = float(i) / float(cells), v = float(j) / float(cells);
            p.vertices.push_back({origin + u * edgeU + v * edgeV, n, {u, v}});
        }
    for (int j = 0; j < cells; ++j)
        for (int i = 0; i < cells; ++i) {
            const uint32_t a = uint32_t(j * (cells + 1) + i), b = a + 1, c = a + uint32_t(cells + 1), d = c + 1;
            p.indices.insert(p.indices.end(), {a, b, d, a, d, c});
        }
    return finishPrimitive(p);
}

} // namespace obscura::test
