#pragma once
// Scenes built in code for the effect tests.
#include <cmath>
#include <functional>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/scene.h"

namespace obscura::test {

// An n x n grid over the unit square in the XY plane facing +Z, UV (u, v) with v running down
// (glTF): position (u - 1/2, 1/2 - v, height(u, v)), normals from `normal` (default +Z).
inline scene::Primitive grid(int n, const std::function<float(float, float)>& height = nullptr,
                             const std::function<glm::vec3(float, float)>& normal = nullptr) {
    scene::Primitive p;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const float u = float(i) / n, v = float(j) / n;
            scene::Vertex vx;
            vx.position = {u - 0.5f, 0.5f - v, height ? height(u, v) : 0.0f};
            vx.normal = normal ? normal(u, v) : glm::vec3(0, 0, 1);
            vx.uv0 = {u, v};
            p.vertices.push_back(vx);
        }
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const uint32_t a = uint32_t(j * (n + 1) + i), b = a + 1, c = a + uint32_t(n + 1), d = c + 1;
            p.indices.insert(p.indices.end(), {a, c, b, b, c, d});
        }
    p.material = 0;
    p.boundsMin = {-0.5f, -0.5f, -0.1f};
    p.boundsMax = {0.5f, 0.5f, 0.1f};
    p.hasTexcoords = true;
    return p;
}

// One primitive, one material, an orthographic camera looking down -Z at the unit square.
inline scene::Scene singlePrimitiveScene(const scene::Primitive& p, const scene::Material& m, bool orthographic = true) {
    scene::Scene s;
    s.source = "in-memory effect scene";
    scene::Mesh mesh;
    mesh.primitives.push_back(p);
    s.meshes.push_back(mesh);
    s.instances.push_back({0, 0, glm::mat4(1)});
    s.materials.push_back(m);
    scene::Camera cam;
    cam.type = orthographic ? scene::Camera::Type::Orthographic : scene::Camera::Type::Perspective;
    cam.world = glm::translate(glm::mat4(1), glm::vec3(0, 0, 2));
    cam.xmag = cam.ymag = 0.5f;
    cam.znear = 0.1f;
    cam.zfar = 10.0f;
    cam.yfov = 0.6f;
    s.cameras.push_back(cam);
    s.boundsMin = p.boundsMin;
    s.boundsMax = p.boundsMax;
    return s;
}

} // namespace obscura::test
