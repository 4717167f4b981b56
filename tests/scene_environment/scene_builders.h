#pragma once
// In-memory scenes for the scene-environment tests: boxes, spheres and a closed room, each
// instance its own node.
#include <cmath>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace obscura::test {

inline int addPrimitive(scene::Scene& s, scene::Primitive p, const glm::mat4& world) {
    p.boundsMin = glm::vec3(1e30f);
    p.boundsMax = glm::vec3(-1e30f);
    for (const auto& v : p.vertices) {
        p.boundsMin = glm::min(p.boundsMin, v.position);
        p.boundsMax = glm::max(p.boundsMax, v.position);
    }
    scene::Mesh mesh;
    mesh.primitives.push_back(p);
    s.meshes.push_back(mesh);
    const int node = int(s.instances.size());
    s.instances.push_back({int(s.meshes.size() - 1), node, world});
    for (int c = 0; c < 8; ++c) {
        const glm::vec3 corner((c & 1) ? p.boundsMax.x : p.boundsMin.x, (c & 2) ? p.boundsMax.y : p.boundsMin.y,
                               (c & 4) ? p.boundsMax.z : p.boundsMin.z);
        const glm::vec3 w = glm::vec3(world * glm::vec4(corner, 1.0f));
        if (s.instances.size() == 1 && c == 0) s.boundsMin = s.boundsMax = w;
        s.boundsMin = glm::min(s.boundsMin, w);
        s.boundsMax = glm::max(s.boundsMax, w);
    }
    return node;
}

// An axis-aligned box of half-size h around c; inward: normals and winding face the inside.
inline scene::Primitive boxPrimitive(glm::vec3 h, int material, bool inward = false) {
    scene::Primitive p;
    p.material = material;
    for (int axis = 0; axis < 3; ++axis)
        for (int sign = -1; sign <= 1; sign += 2) {
            glm::vec3 n(0);
            n[axis] = float(sign);
            const int a = (axis + 1) % 3, b = (axis + 2) % 3;
            glm::vec3 u(0), v(0);
            u[a] = 1;
            v[b] = 1;
            if (sign < 0) std::swap(u, v); // keep u x v = n
            const uint32_t base = uint32_t(p.vertices.size());
            for (int k = 0; k < 4; ++k) {
                const float su = (k == 1 || k == 2) ? 1.0f : -1.0f, sv = (k >= 2) ? 1.0f : -1.0f;
                scene::Vertex vx;
                vx.position = (n + su * u + sv * v) * h;
                vx.normal = inward ? -n : n;
                p.vertices.push_back(vx);
            }
            const uint32_t quad[6] = {0, 1, 2, 0, 2, 3};
            for (int k = 0; k < 6; ++k) p.indices.push_back(base + quad[inward ? 5 - k : k]);
        }
    return p;
}

inline scene::Primitive spherePrimitive(float radius, int material, int segments = 48, int rings = 24) {
    scene::Primitive p;
    p.material = material;
    for (int r = 0; r <= rings; ++r)
        for (int s = 0; s <= segments; ++s) {
            const float theta = float(M_PI) * float(r) / float(rings), phi = 2.0f * float(M_PI) * float(s) / float(segments);
            const glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi));
            scene::Vertex v;
            v.position = n * radius;
            v.normal = n;
            p.vertices.push_back(v);
        }
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            const uint32_t a = uint32_t(r * (segments + 1) + s), b = a + uint32_t(segments + 1);
            for (uint32_t i : {a, b, a + 1, a + 1, b, b + 1}) p.indices.push_back(i);
        }
    return p;
}

inline scene::Material coloured(glm::vec3 c, bool doubleSided = false) {
    scene::Material m;
    m.baseColorFactor = glm::vec4(c, 1.0f);
    m.metallic = 0.0f;
    m.roughness = 1.0f;
    m.doubleSided = doubleSided;
    return m;
}

inline glm::mat4 translation(glm::vec3 t) {
    glm::mat4 m(1.0f);
    m[3] = glm::vec4(t, 1.0f);
    return m;
}

} // namespace obscura::test
