#pragma once
// The OpenGL fixed-function reference: a loaded scene drawn by Mesa's legacy GL through
// OSMesa (llvmpipe) with GL's own state (glTexGen, the texture matrix, glTexEnv,
// GL_NORMALIZE, cube maps, glLight/glMaterial/glLightModel), as a GL 2.1 program would draw
// it. The tests compare Obscura with it; obscura-bench times it as the peer. Nothing here is
// Obscura's own rendering: every value comes from GL.
//
// What GL is given, per the contract (docs/scene-format.md):
// - texture unit 0: the base-colour texture (TEXCOORD_0, KHR_texture_transform as the texture
//   matrix, MODULATE); then the texture-shading table; then the OBSCURA_texgen texture with
//   its combine (the units present, in that order).
// - unlit materials: colour = baseColorFactor x vertex colour; lit materials: GL lighting
//   ("Lighting of plain glTF materials", mode gl), headlight when the scene has no light.
// - OBSCURA_texture_shading: the table (computed on the CPU) on the unit after the base
//   colour, (s, t) computed per vertex from the first light and given with glTexCoord, lighting
//   off, combined as `combine` says; per-pixel evaluation has no GL form (refused, or drawn
//   per vertex under MissingMap::StandIn, for timing).
// - the eye planes under the modelview `eyePlaneSpace` says; cube lookups in "world" space
//   (`cubeSpace`, the default) get the inverse view rotation in the texture matrix
//   (T = textureMatrix * R_view^-1), "eye" ones the texture matrix alone.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "image/image_io.h"
#include "render/camera.h"
#include "render/render_plan.h"
#include "scene/scene.h"

namespace obscura::gl_reference {

// A caller-supplied picture of a map that Obscura builds with a compute pass (for instance
// computed on the CPU by tools/cpu_reference/map_reference): one image (sphere, Phong map, contouring
// stripes) or six cube faces (+X, -X, +Y, -Y, +Z, -Z).
struct MapImages {
    std::vector<scene::Image> images;
    scene::Sampler sampler{9729, 9729, 33071, 33071}; // glTF codes; default LINEAR, clamp
};

// What to do with a texgen source of kind `generated` that `generatedMaps` does not supply.
enum class MissingMap {
    Refuse,  // throw std::invalid_argument naming the map
    StandIn, // a grey texture of the size the scene asks for (timing: the cost does not depend on texels)
};

struct Options {
    uint32_t width = 256, height = 256;
    ViewSetup view;                      // as cameraView() gives it; its Vulkan projection is taken back to GL's
    ColorMode color = ColorMode::Legacy; // Srgb: sRGB colour textures and an sRGB framebuffer
    glm::vec4 clearColor{0, 0, 0, 1};    // GL's default black (opaque, so the PNG is)
    std::map<scene::GeneratedMap, MapImages> generatedMaps;
    MissingMap missingMap = MissingMap::Refuse;
    // A deliberate mistake for negative controls: the eye planes are given under the other
    // modelview (identity instead of the view, or the reverse).
    bool eyePlanesUnderOtherModelview = false;
};

// GL's projection (y up, z in -1..1) for a view whose projection is in Vulkan's clip space.
glm::dmat4 glProjection(const ViewSetup& view);

// A GL context with the scene uploaded (textures, vertex buffers) once; draw() may run many
// times (what the bench times), read() returns the last frame.
class FixedFunctionGl {
public:
    // Throws std::runtime_error when OSMesa cannot make a context, std::invalid_argument for
    // what GL cannot be given (a generated map without its image under MissingMap::Refuse).
    FixedFunctionGl(const scene::Scene& scene, const Options& options);
    ~FixedFunctionGl();
    FixedFunctionGl(const FixedFunctionGl&) = delete;
    FixedFunctionGl& operator=(const FixedFunctionGl&) = delete;

    void setView(const ViewSetup& view);
    // glClear, every draw, glFinish: one frame, nothing read back.
    void draw();
    // The framebuffer, row 0 = top (as Obscura's images).
    Rgba8Image read() const;
    // glGetError after the last draw (GL_NO_ERROR = 0).
    unsigned glError() const { return lastError_; }
    std::string rendererName() const; // GL_RENDERER
    // Lights beyond GL 2.1's guaranteed 8 that were dropped (0 when the scene has at most 8).
    size_t droppedLights() const;

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
    unsigned lastError_ = 0;
};

// One frame: construct, draw, read. Throws as the constructor, and std::runtime_error when
// GL reported an error.
Rgba8Image renderWithGl(const scene::Scene& scene, const Options& options);

} // namespace obscura::gl_reference
