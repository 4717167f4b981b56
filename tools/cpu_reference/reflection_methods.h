#pragma once
// What the accuracy bench needs for the scene as environment: one mirror material reflecting by each method in
// turn (sphere map or cube map built from the scene, or the per-pixel ray-traced truth), the
// mirror's pixels as a mask, and the error of an image against the truth.
#include <cstdint>
#include <vector>

#include "image/image_io.h"
#include "scene/scene.h"

namespace obscura::raytrace {

enum class ReflectionMethod { SphereMap, CubeMap, RayTraced };
// The method's name: its generated map's ("sphereMap", "cubeMap"), or "rayTraced".
const char* toString(ReflectionMethod method);

// `scene` with material `material`'s OBSCURA_texgen set to reflect by `method`: SPHERE_MAP (s, t)
// from the generated sphereMap, REFLECTION_MAP (s, t, r) from the generated cubeMap, or
// "rayTraced"; combine REPLACE. The scene's OBSCURA_environment must name the map's size.
scene::Scene withReflectionMethod(const scene::Scene& scene, int material, ReflectionMethod method);

// The environment's node (OBSCURA_environment source "scene") as the only mirror: instances of
// other nodes whose materials reflect (generated sphereMap, cubeMap, rayTraced) are removed, and
// every other instance is scaled by `surroundingsScale` about the origin (8: the same angular
// size from the mirror, nearly no parallax). `material` receives the mirror's material (-1: none).
scene::Scene singleMirrorScene(const scene::Scene& scene, float surroundingsScale, int& material);

// `scene` with material `material` unlit, colour `color` and no texgen: render it twice (black,
// white) and the pixels that differ are the mirror's (reflectionMask).
scene::Scene withFlatMaterial(const scene::Scene& scene, int material, glm::vec3 color);
std::vector<uint8_t> reflectionMask(const RgbaFloatImage& black, const RgbaFloatImage& white);

struct ImageError {
    double mean = 0; // mean over pixels and RGB of |a - truth| (linear)
    double rmse = 0;
    double max = 0;
    size_t pixels = 0; // pixels compared
};
// Over the pixels where mask is non-zero (every pixel when mask is null); colours clamped to
// [0, 1] first, as an 8-bit target shows them.
ImageError imageError(const RgbaFloatImage& a, const RgbaFloatImage& truth, const std::vector<uint8_t>* mask = nullptr);

} // namespace obscura::raytrace
