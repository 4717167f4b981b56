#include "reflection_methods.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace obscura::raytrace {

namespace {
scene::GeneratedMap generatedMap(ReflectionMethod method) {
    return method == ReflectionMethod::SphereMap ? scene::GeneratedMap::SphereMap : scene::GeneratedMap::CubeMap;
}
} // namespace

const char* toString(ReflectionMethod method) {
    return method == ReflectionMethod::RayTraced ? "rayTraced" : scene::toString(generatedMap(method));
}

scene::Scene withReflectionMethod(const scene::Scene& scene, int material, ReflectionMethod method) {
    scene::Scene out = scene;
    scene::Material& m = out.materials.at(size_t(material));
    scene::TexgenExtension tg;
    tg.combine = scene::Combine::Replace;
    if (method == ReflectionMethod::RayTraced)
        tg.source.kind = scene::TextureSourceKind::RayTraced;
    else
        scene::sampleGeneratedMap(tg, generatedMap(method));
    m.texgen = tg;
    return out;
}

scene::Scene singleMirrorScene(const scene::Scene& scene, float surroundingsScale, int& material) {
    scene::Scene out = scene;
    material = -1;
    if (!scene.environment || scene.environment->sourceKind != scene::EnvironmentSourceKind::SceneNode)
        throw std::invalid_argument("singleMirrorScene: the scene's environment is not a scene node");
    const int node = scene.environment->sceneNode;
    out.instances.clear();
    for (const auto& inst : scene.instances) {
        const auto& prims = scene.meshes[size_t(inst.mesh)].primitives;
        if (inst.node == node) {
            if (!prims.empty()) material = prims[0].material;
            out.instances.push_back(inst);
            continue;
        }
        bool reflects = false;
        for (const auto& p : prims) {
            const auto& tg = scene::materialOf(scene, p.material).texgen;
            reflects |= tg && (tg->source.generatedKind(scene::GeneratedMap::SphereMap) ||
                               tg->source.generatedKind(scene::GeneratedMap::CubeMap) ||
                               tg->source.kind == scene::TextureSourceKind::RayTraced);
        }
        if (reflects) continue;
        scene::MeshInstance scaled = inst;
        glm::mat4 s(surroundingsScale);
        s[3][3] = 1.0f;
        scaled.world = s * inst.world;
        out.instances.push_back(scaled);
    }
    return out;
}

scene::Scene withFlatMaterial(const scene::Scene& scene, int material, glm::vec3 color) {
    scene::Scene out = scene;
    scene::Material& m = out.materials.at(size_t(material));
    m.texgen.reset();
    m.bump.reset();
    m.textureShading.reset();
    m.baseColorTexture = {};
    m.unlit = true;
    m.baseColorFactor = glm::vec4(color, 1.0f);
    return out;
}

std::vector<uint8_t> reflectionMask(const RgbaFloatImage& black, const RgbaFloatImage& white) {
    if (black.width != white.width || black.height != white.height) throw std::invalid_argument("reflectionMask: sizes differ");
    std::vector<uint8_t> mask(size_t(black.width) * black.height, 0);
    for (size_t p = 0; p < mask.size(); ++p)
        for (int c = 0; c < 3; ++c) mask[p] |= std::fabs(black.pixels[p * 4 + c] - white.pixels[p * 4 + c]) > 0.5f ? 1 : 0;
    return mask;
}

ImageError imageError(const RgbaFloatImage& a, const RgbaFloatImage& truth, const std::vector<uint8_t>* mask) {
    if (a.width != truth.width || a.height != truth.height) throw std::invalid_argument("imageError: sizes differ");
    ImageError e;
    double sum = 0, sum2 = 0;
    const size_t n = size_t(a.width) * a.height;
    for (size_t p = 0; p < n; ++p) {
        if (mask && !(*mask)[p]) continue;
        e.pixels++;
        for (int c = 0; c < 3; ++c) {
            const double d = std::fabs(std::clamp(double(a.pixels[p * 4 + c]), 0.0, 1.0) -
                                       std::clamp(double(truth.pixels[p * 4 + c]), 0.0, 1.0));
            sum += d;
            sum2 += d * d;
            e.max = std::max(e.max, d);
        }
    }
    if (e.pixels > 0) {
        e.mean = sum / double(3 * e.pixels);
        e.rmse = std::sqrt(sum2 / double(3 * e.pixels));
    }
    return e;
}

} // namespace obscura::raytrace
