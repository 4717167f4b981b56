#pragma once
// Double-precision CPU twins of the map-building compute shaders (shaders/sky.glsl,
// map_common.glsl, sphere_map.comp, cube_map.comp, phong_map.comp, contour_stripes.comp,
// shading_table.glsl): the exact references the tests and the accuracy bench compare with.
#include <functional>
#include <vector>

#include <glm/glm.hpp>

#include "render/camera.h"
#include "render/maps/cube_faces.h"
#include "scene/scene.h"

namespace obscura::reference {

// Each kind of generated map's part in the CPU references (one line a kind in
// scene/generated_maps.def, defined as reference::k<Id>Reference in the kind's own file in
// tools/cpu_reference/maps/): its texels for a scene and a view, and what tools/gl_reference
// needs to give them to GL as a program gives GL a map it made itself.
struct MapReference {
    // The map's images (one, or the six cube faces +X -X +Y -Y +Z -Z) in its texel format for the
    // scene seen through `view`; throws std::invalid_argument where the kind has no CPU twin for
    // the scene. Null: none at all (`without` says why).
    std::vector<scene::Image> (*images)(const scene::Scene& scene, const ViewSetup& view) = nullptr;
    const char* without = nullptr;
    // How GL samples it, as the renderer does (glTF codes: mipmapped, trilinear, clamped).
    scene::Sampler glSampler{9729, 9987, 33071, 33071};
};
#define OBSCURA_GENERATED_MAP(Id) extern const MapReference k##Id##Reference;
#include "scene/generated_maps.def"
#undef OBSCURA_GENERATED_MAP
const MapReference& mapReferenceOf(scene::GeneratedMap kind);

// What every kind's images are computed with: the size the scene gives (256 where it gives none,
// as a stand-in), OBSCURA_environment's k x k supersamples, the texel format (the kind's own, else
// the scene's) and the sky's sun (as the map passes take it).
struct MapTexels {
    int size = 256;
    int samples = 1;
    scene::MapFormat format = scene::MapFormat::RGBA16F;
    glm::dvec3 sun{0};
    scene::GeneratedMapSettings settings;
};
MapTexels mapTexelsOf(const scene::Scene& scene, scene::GeneratedMap kind);
// A width x height image of texel(i, j), stored as GL is given it: 8-bit UNORM (clamped, rounded
// to nearest as Vulkan's UNORM conversion is) for RGBA8, float otherwise.
scene::Image mapImage(int width, int height, scene::MapFormat format, const std::function<glm::dvec3(int i, int j)>& texel);
// Throws std::invalid_argument unless the scene's environment is the procedural sky, the one
// source the CPU twins compute.
void requireProceduralSky(const scene::Scene& scene, scene::GeneratedMap kind);

glm::dvec3 skyColor(glm::dvec3 direction, glm::dvec3 sunDirection);
// Reflection (eye space) stored at sphere-map disc point (x, y); (0,0,-1) outside the disc.
glm::dvec3 sphereMapReflection(glm::dvec2 disc);
// Texel (i, j) of an N x N sphere map of the sky, k x k supersamples, for a view whose rotation
// takes eye to world by `eyeToWorld`.
glm::dvec3 sphereMapTexel(int i, int j, int N, int k, const glm::dmat3& eyeToWorld, glm::dvec3 sun);
// Direction through face coordinate (sc, tc) in [-1, 1] of cube face `face` (+X -X +Y -Y +Z -Z):
// the engine's, which its scene cube is drawn with.
using obscura::cubeDirection;
glm::dvec3 cubeMapTexel(int face, int i, int j, int N, int k, glm::dvec3 sun);
glm::dvec3 phongMapTexel(int i, int j, int N, int k, glm::dvec3 eyeLightDirection, glm::dvec3 specular, double shininess);
double contourStripeTexel(int i, int N, int k, double width);
// pow with the shaders' conventions (common_math.glsl safePow).
double safePow(double x, double n);
glm::dvec3 phongTable(double s, double t, glm::dvec3 ambient, glm::dvec3 diffuse, glm::dvec3 specular, double n);
glm::dvec3 seeligerTable(double s, double t, glm::dvec3 ambient, glm::dvec3 diffuse);

} // namespace obscura::reference
