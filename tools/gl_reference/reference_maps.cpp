#include "reference_maps.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "render/maps/map_passes.h"
#include "map_reference.h"

namespace obscura::gl_reference {
namespace {

using scene::GeneratedMap;

// The first light as the Phong map sees it: the unit eye-space direction from the eye to the
// light (directional: towards it); no light: the headlight (0, 0, 1).
glm::dvec3 phongLight(const scene::Scene& s, const ViewSetup& view) {
    if (s.lights.empty()) return {0, 0, 1};
    const scene::Light& l = s.lights[0];
    if (l.type == scene::Light::Type::Directional) return glm::normalize(glm::dmat3(view.view) * -glm::dvec3(l.direction));
    return glm::normalize(glm::dvec3(view.view * glm::dvec4(glm::dvec3(l.position), 1.0)));
}

// One texel value as GL is given it: 8-bit UNORM (clamped, rounded to nearest as Vulkan's UNORM
// conversion is) for an RGBA8 map, float otherwise. An RGBA16F map is handed over in float:
// Vulkan lets an implementation round to half either to nearest or towards zero, and lavapipe's
// maps are closer to the unrounded value (sphere-map chrome scene against GL: 64.9 dB given
// float, 59.3 dB given round-to-nearest halves).
class TexelWriter {
public:
    TexelWriter(scene::Image& img, scene::MapFormat format) : img_(img), format_(format) {}
    void put(glm::dvec3 c) {
        if (format_ == scene::MapFormat::RGBA8) {
            for (int k = 0; k < 3; ++k) img_.rgba8.push_back(uint8_t(std::lround(255.0 * std::clamp(c[k], 0.0, 1.0))));
            img_.rgba8.push_back(255);
            return;
        }
        for (int k = 0; k < 3; ++k) img_.rgba32f.push_back(float(c[k]));
        img_.rgba32f.push_back(1.0f);
    }

private:
    scene::Image& img_;
    scene::MapFormat format_;
};

// The renderer samples its generated maps with mipmaps (built from level 0) and trilinear
// filtering; GL is given the same (glGenerateMipmap).
const scene::Sampler kTrilinearClamp{9729, 9987, 33071, 33071};

// A width x height map image, texel (i, j) from texel(i, j), stored in the map's format.
scene::Image mapImage(int width, int height, scene::MapFormat format, const std::function<glm::dvec3(int i, int j)>& texel) {
    scene::Image img;
    img.width = uint32_t(width);
    img.height = uint32_t(height);
    TexelWriter w(img, format);
    for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i) w.put(texel(i, j));
    return img;
}

} // namespace

std::map<GeneratedMap, MapImages> referenceMaps(const scene::Scene& s, const ViewSetup& view) {
    std::map<GeneratedMap, MapImages> out;
    const scene::EnvironmentExtension env = s.environment ? *s.environment : scene::EnvironmentExtension{};
    const int k = std::max(env.samples, 1);
    const glm::dvec3 sun(skySunDirection(s)); // the sky's sun, as the map passes take it
    auto sizeOr = [](int size) { return size > 0 ? size : 256; };
    auto needsSky = [&](GeneratedMap map) {
        if (env.sourceKind != scene::EnvironmentSourceKind::ProceduralSky)
            throw std::invalid_argument(std::string("gl_reference::referenceMaps: ") + s.source.string() + ": the " +
                                        scene::toString(map) + " of a non-procedural environment source has no CPU twin here");
    };
    for (const auto& m : s.materials) {
        if (!m.texgen || m.texgen->source.kind != scene::TextureSourceKind::Generated) continue;
        const GeneratedMap map = m.texgen->source.generated;
        if (out.count(map)) continue;
        MapImages images;
        switch (map) {
        case GeneratedMap::SphereMap: {
            needsSky(map);
            const int N = sizeOr(env.sphereMapSize);
            const glm::dmat3 eyeToWorld = glm::transpose(glm::dmat3(view.view)); // r_world = R_view^-1 r_eye
            images.images.push_back(
                mapImage(N, N, env.format, [&](int i, int j) { return reference::sphereMapTexel(i, j, N, k, eyeToWorld, sun); }));
            images.sampler = kTrilinearClamp;
            break;
        }
        case GeneratedMap::CubeMap: {
            needsSky(map);
            const int N = sizeOr(env.cubeMapSize);
            for (int f = 0; f < 6; ++f)
                images.images.push_back(
                    mapImage(N, N, env.format, [&](int i, int j) { return reference::cubeMapTexel(f, i, j, N, k, sun); }));
            images.sampler = kTrilinearClamp;
            break;
        }
        case GeneratedMap::PhongMap: {
            const int N = sizeOr(env.phongMapSize);
            const glm::dvec3 L = phongLight(s, view);
            images.images.push_back(mapImage(N, N, env.format, [&](int i, int j) {
                return reference::phongMapTexel(i, j, N, k, L, glm::dvec3(env.phongSpecular), env.phongShininess);
            }));
            images.sampler = kTrilinearClamp;
            break;
        }
        case GeneratedMap::ContourStripes: {
            const int N = sizeOr(env.contourStripesSize);
            // Contouring stripes are always RGBA8 (docs/scene-format.md).
            images.images.push_back(mapImage(N, 1, scene::MapFormat::RGBA8, [&](int i, int) {
                return glm::dvec3(reference::contourStripeTexel(i, N, k, env.contourStripesWidth));
            }));
            images.sampler = scene::Sampler{9729, 9987, 10497, 33071}; // trilinear, repeat along s (the contract's stripes)
            break;
        }
        case GeneratedMap::RayTraced:
            throw std::invalid_argument("gl_reference::referenceMaps: \"rayTraced\" is not a map GL can be given");
        case GeneratedMap::IblSource:
        case GeneratedMap::SpecularEnvironment:
        case GeneratedMap::Irradiance:
        case GeneratedMap::BrdfTable: // the pbr mode's maps: no texgen samples them, and GL has no pbr mode
            throw std::invalid_argument(std::string("gl_reference::referenceMaps: \"") + scene::toString(map) +
                                        "\" belongs to the pbr lighting mode, which GL does not draw");
        }
        out[map] = images;
    }
    return out;
}

} // namespace obscura::gl_reference
