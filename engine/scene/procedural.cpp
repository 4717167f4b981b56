#include "scene/procedural.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace obscura::scene {

Primitive finishPrimitive(Primitive p) {
    p.boundsMin = glm::vec3(1e30f);
    p.boundsMax = glm::vec3(-1e30f);
    for (const auto& v : p.vertices) {
        p.boundsMin = glm::min(p.boundsMin, v.position);
        p.boundsMax = glm::max(p.boundsMax, v.position);
    }
    p.hasTexcoords = true;
    return p;
}

Primitive uvSphere(float radius, int slices, int stacks) {
    Primitive p;
    for (int j = 0; j <= stacks; ++j)
        for (int i = 0; i <= slices; ++i) {
            const double theta = M_PI * double(j) / double(stacks); // from +y down
            const double phi = 2.0 * M_PI * double(i) / double(slices);
            const glm::vec3 n(std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi));
            Vertex v;
            v.position = n * radius;
            v.normal = n;
            v.uv0 = {float(i) / float(slices), float(j) / float(stacks)};
            v.tangent = glm::vec4(std::cos(phi), 0, -std::sin(phi), 1);
            p.vertices.push_back(v);
        }
    for (int j = 0; j < stacks; ++j)
        for (int i = 0; i < slices; ++i) {
            const uint32_t a = uint32_t(j * (slices + 1) + i), b = a + 1, c = a + uint32_t(slices + 1), d = c + 1;
            if (j > 0) p.indices.insert(p.indices.end(), {a, c, b});
            if (j + 1 < stacks) p.indices.insert(p.indices.end(), {b, c, d});
        }
    p.hasTangents = true;
    return finishPrimitive(p);
}

Primitive gridQuad(glm::vec3 origin, glm::vec3 edgeU, glm::vec3 edgeV, int cells) {
    Primitive p;
    const glm::vec3 n = glm::normalize(glm::cross(edgeU, edgeV));
    for (int j = 0; j <= cells; ++j)
        for (int i = 0; i <= cells; ++i) {
            const float u = float(i) / float(cells), v = float(j) / float(cells);
            Vertex vx;
            vx.position = origin + u * edgeU + v * edgeV;
            vx.normal = n;
            vx.uv0 = {u, v};
            vx.tangent = glm::vec4(glm::normalize(edgeU), 1);
            p.vertices.push_back(vx);
        }
    for (int j = 0; j < cells; ++j)
        for (int i = 0; i < cells; ++i) {
            const uint32_t a = uint32_t(j * (cells + 1) + i), b = a + 1, c = a + uint32_t(cells + 1), d = c + 1;
            p.indices.insert(p.indices.end(), {a, b, c, b, d, c}); // counter-clockwise seen from n
        }
    p.hasTangents = true;
    return finishPrimitive(p);
}

namespace {
// width x height texels of 4 channels, row 0 first, from texel(x, y).
template <typename Channel, typename Texel>
std::vector<Channel> texelsOf(uint32_t width, uint32_t height, const std::function<Texel(uint32_t x, uint32_t y)>& texel) {
    std::vector<Channel> texels;
    texels.reserve(size_t(width) * height * 4);
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x) {
            const Texel c = texel(x, y);
            texels.insert(texels.end(), {c.r, c.g, c.b, c.a});
        }
    return texels;
}
} // namespace

Image rgba8Image(uint32_t width, uint32_t height, const std::function<glm::u8vec4(uint32_t x, uint32_t y)>& texel) {
    return Image{.width = width, .height = height, .rgba8 = texelsOf<uint8_t>(width, height, texel)};
}

Image rgba32fImage(uint32_t width, uint32_t height, const std::function<glm::vec4(uint32_t x, uint32_t y)>& texel) {
    return Image{.width = width, .height = height, .rgba32f = texelsOf<float>(width, height, texel)};
}

Camera cameraLookingAt(glm::vec3 eye, glm::vec3 target, float yfov, float znear, float zfar) {
    Camera cam;
    cam.yfov = yfov;
    cam.znear = znear;
    cam.zfar = zfar;
    cam.world = glm::inverse(glm::lookAt(eye, target, glm::vec3(0, 1, 0)));
    return cam;
}

} // namespace obscura::scene
