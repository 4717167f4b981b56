#include "map_reference.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "render/maps/map_kind.h"
#include "render/maps/map_passes.h"

namespace obscura::reference {

const MapReference& mapReferenceOf(scene::GeneratedMap kind) {
    switch (kind) {
#define OBSCURA_GENERATED_MAP(Id)                                                                                                \
    case scene::GeneratedMap::Id:                                                                                                \
        return k##Id##Reference;
#include "scene/generated_maps.def"
#undef OBSCURA_GENERATED_MAP
    }
    return kSphereMapReference; // not reached: the switch names every kind
}

MapTexels mapTexelsOf(const scene::Scene& scene, scene::GeneratedMap kind) {
    MapTexels t;
    t.settings = scene::generatedMapSettings(scene.environment, kind);
    if (t.settings.size > 0) t.size = t.settings.size;
    const scene::EnvironmentExtension env = scene.environment ? *scene.environment : scene::EnvironmentExtension{};
    t.samples = std::max(t.settings.samples ? t.settings.samples : env.samples, 1);
    t.format = mapKindOf(kind).format.value_or(env.format);
    t.sun = glm::dvec3(skySunDirection(scene));
    return t;
}

scene::Image mapImage(int width, int height, scene::MapFormat format, const std::function<glm::dvec3(int i, int j)>& texel) {
    scene::Image img;
    img.width = uint32_t(width);
    img.height = uint32_t(height);
    for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i) {
            const glm::dvec3 c = texel(i, j);
            if (format == scene::MapFormat::RGBA8) {
                for (int k = 0; k < 3; ++k) img.rgba8.push_back(uint8_t(std::lround(255.0 * std::clamp(c[k], 0.0, 1.0))));
                img.rgba8.push_back(255);
            } else {
                for (int k = 0; k < 3; ++k) img.rgba32f.push_back(float(c[k]));
                img.rgba32f.push_back(1.0f);
            }
        }
    return img;
}

void requireProceduralSky(const scene::Scene& scene, scene::GeneratedMap kind) {
    const auto source = scene.environment ? scene.environment->sourceKind : scene::EnvironmentSourceKind::ProceduralSky;
    if (source != scene::EnvironmentSourceKind::ProceduralSky)
        throw std::invalid_argument(std::string("reference: ") + scene.source.string() + ": the " + scene::toString(kind) +
                                    " of a non-procedural environment source has no CPU twin here");
}

glm::dvec3 skyColor(glm::dvec3 d, glm::dvec3 sun) {
    const glm::dvec3 zenith(0.10, 0.30, 0.80), horizon(0.70, 0.80, 0.95), ground(0.30, 0.25, 0.20);
    if (glm::dot(d, sun) >= std::cos(2.0 * M_PI / 180.0)) return {10.0, 9.5, 8.0};
    if (d.y >= 0.0) return horizon + (zenith - horizon) * std::sqrt(d.y);
    return horizon + (ground - horizon) * std::min(1.0, -8.0 * d.y);
}

glm::dvec3 sphereMapReflection(glm::dvec2 disc) {
    const double rr = glm::dot(disc, disc);
    if (rr >= 1.0) return {0, 0, -1};
    const glm::dvec3 n(disc, std::sqrt(1.0 - rr));
    const glm::dvec3 i(0, 0, -1);
    return i - 2.0 * glm::dot(n, i) * n;
}

namespace {
glm::dvec2 discPoint(int i, int j, int a, int b, int N, int k) {
    const glm::dvec2 st((i + (a + 0.5) / k) / N, (j + (b + 0.5) / k) / N);
    return 2.0 * st - 1.0;
}
} // namespace

glm::dvec3 sphereMapTexel(int i, int j, int N, int k, const glm::dmat3& eyeToWorld, glm::dvec3 sun) {
    glm::dvec3 sum(0);
    for (int b = 0; b < k; ++b)
        for (int a = 0; a < k; ++a)
            sum += skyColor(glm::normalize(eyeToWorld * sphereMapReflection(discPoint(i, j, a, b, N, k))), sun);
    return sum / double(k * k);
}

glm::dvec3 cubeMapTexel(int face, int i, int j, int N, int k, glm::dvec3 sun) {
    glm::dvec3 sum(0);
    for (int b = 0; b < k; ++b)
        for (int a = 0; a < k; ++a) sum += skyColor(glm::normalize(cubeDirection(face, discPoint(i, j, a, b, N, k))), sun);
    return sum / double(k * k);
}

double safePow(double x, double n) {
    if (n <= 0.0) return 1.0;
    if (x <= 0.0) return 0.0;
    return std::pow(x, n);
}

glm::dvec3 phongMapTexel(int i, int j, int N, int k, glm::dvec3 L, glm::dvec3 specular, double shininess) {
    glm::dvec3 sum(0);
    for (int b = 0; b < k; ++b)
        for (int a = 0; a < k; ++a)
            sum += specular * safePow(std::max(glm::dot(sphereMapReflection(discPoint(i, j, a, b, N, k)), L), 0.0), shininess);
    return sum / double(k * k);
}

double contourStripeTexel(int i, int N, int k, double width) {
    double white = 0;
    for (int a = 0; a < k; ++a) white += ((i + (a + 0.5) / k) / N < width) ? 0.0 : 1.0;
    return white / k;
}

glm::dvec3 phongTable(double s, double t, glm::dvec3 ambient, glm::dvec3 diffuse, glm::dvec3 specular, double n) {
    return ambient + diffuse * s + specular * safePow(t, n);
}

glm::dvec3 seeligerTable(double s, double t, glm::dvec3 ambient, glm::dvec3 diffuse) {
    const double sum = s + t;
    return sum > 0.0 ? ambient + diffuse * (s / sum) : ambient;
}

} // namespace obscura::reference
