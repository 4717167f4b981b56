#include "scene/geometry.h"

#include <cmath>

namespace obscura::scene {

std::vector<uint32_t> triangulate(const std::vector<uint32_t>& in, int mode) {
    if (mode == 4) return std::vector<uint32_t>(in.begin(), in.begin() + (in.size() / 3) * 3);
    std::vector<uint32_t> out;
    if (in.size() < 3) return out;
    out.reserve((in.size() - 2) * 3);
    for (size_t i = 2; i < in.size(); ++i) {
        if (mode == 5) { // strip: keep the winding of the first triangle (glTF spec, 3.7.2.1)
            if (i % 2 == 0)
                out.insert(out.end(), {in[i - 2], in[i - 1], in[i]});
            else
                out.insert(out.end(), {in[i - 1], in[i - 2], in[i]});
        } else { // fan
            out.insert(out.end(), {in[0], in[i - 1], in[i]});
        }
    }
    return out;
}

namespace {
glm::vec3 faceNormal(const Primitive& p, size_t t) {
    const glm::vec3 a = p.vertices[p.indices[t]].position, b = p.vertices[p.indices[t + 1]].position,
                    c = p.vertices[p.indices[t + 2]].position;
    return glm::cross(b - a, c - a); // area-weighted
}
glm::vec3 safeNormalize(glm::vec3 v, glm::vec3 fallback) {
    const float len = glm::length(v);
    return (len > 1e-30f && std::isfinite(len)) ? v / len : fallback;
}
} // namespace

void makeFlatNormals(Primitive& p) {
    std::vector<Vertex> flat;
    flat.reserve(p.indices.size());
    for (size_t t = 0; t + 2 < p.indices.size(); t += 3) {
        const glm::vec3 n = safeNormalize(faceNormal(p, t), glm::vec3(0, 0, 1));
        for (int k = 0; k < 3; ++k) {
            Vertex v = p.vertices[p.indices[t + k]];
            v.normal = n;
            flat.push_back(v);
        }
    }
    p.vertices = std::move(flat);
    for (size_t i = 0; i < p.indices.size(); ++i) p.indices[i] = uint32_t(i);
}

size_t repairZeroNormals(Primitive& p) {
    std::vector<char> bad(p.vertices.size(), 0);
    size_t count = 0;
    for (size_t i = 0; i < p.vertices.size(); ++i) {
        const float len = glm::length(p.vertices[i].normal);
        if (!(len > 1e-20f)) {
            bad[i] = 1;
            ++count;
        }
    }
    if (!count) return 0;
    std::vector<glm::vec3> sum(p.vertices.size(), glm::vec3(0));
    for (size_t t = 0; t + 2 < p.indices.size(); t += 3) {
        const glm::vec3 n = faceNormal(p, t);
        for (int k = 0; k < 3; ++k) sum[p.indices[t + k]] += n;
    }
    for (size_t i = 0; i < p.vertices.size(); ++i)
        if (bad[i]) p.vertices[i].normal = safeNormalize(sum[i], glm::vec3(0, 0, 1));
    return count;
}

void computeTangents(Primitive& p) {
    std::vector<glm::vec3> dSdu(p.vertices.size(), glm::vec3(0)), dSdv(p.vertices.size(), glm::vec3(0));
    for (size_t t = 0; t + 2 < p.indices.size(); t += 3) {
        const uint32_t i0 = p.indices[t], i1 = p.indices[t + 1], i2 = p.indices[t + 2];
        const glm::vec3 e1 = p.vertices[i1].position - p.vertices[i0].position;
        const glm::vec3 e2 = p.vertices[i2].position - p.vertices[i0].position;
        const glm::vec2 d1 = p.vertices[i1].uv0 - p.vertices[i0].uv0;
        const glm::vec2 d2 = p.vertices[i2].uv0 - p.vertices[i0].uv0;
        const float det = d1.x * d2.y - d2.x * d1.y;
        // Zero-area UV triangles (or dS/du parallel to dS/dv) carry no parameterisation.
        if (!(std::fabs(det) > 1e-20f)) continue;
        const float r = 1.0f / det;
        const glm::vec3 su = (e1 * d2.y - e2 * d1.y) * r;
        const glm::vec3 sv = (e2 * d1.x - e1 * d2.x) * r;
        if (!std::isfinite(su.x + su.y + su.z + sv.x + sv.y + sv.z)) continue;
        for (uint32_t i : {i0, i1, i2}) {
            dSdu[i] += su;
            dSdv[i] += sv;
        }
    }
    for (size_t i = 0; i < p.vertices.size(); ++i) {
        const glm::vec3 n = safeNormalize(p.vertices[i].normal, glm::vec3(0, 0, 1));
        glm::vec3 tangent = dSdu[i] - n * glm::dot(n, dSdu[i]); // Gram-Schmidt
        if (!(glm::length(tangent) > 1e-20f)) {
            // No usable parameterisation: any direction perpendicular to n.
            const glm::vec3 axis = std::fabs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
            tangent = glm::cross(axis, n);
        }
        tangent = glm::normalize(tangent);
        // glTF's bitangent is cross(n, tangent) * w and is the normal texture's +Y, "up" in the
        // image: towards decreasing v (glTF's v runs down the image), against dS/dv.
        const float w = glm::dot(glm::cross(n, tangent), dSdv[i]) > 0.0f ? -1.0f : 1.0f;
        p.vertices[i].tangent = glm::vec4(tangent, w);
    }
    p.hasTangents = true;
}

} // namespace obscura::scene
