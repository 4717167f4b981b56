// Differential test against Mesa's real fixed-function texgen: each case is one scene built
// in code, rendered by Obscura (ColorMode::Legacy, unlit) and by legacy OpenGL
// through OSMesa (tools/gl_reference: glTexGen, GL_NORMALIZE, the texture matrix, glTexEnv), same mesh, camera,
// matrices and texture, then compared pixel by pixel (tests/support/image_compare.h).
// The texgen scenes of scenes/ are compared the same way, made unlit; the maps Obscura
// generates with compute passes are computed on the CPU for GL (tools/gl_reference/
// reference_maps.h) and uploaded as a GL program would upload a map it made itself.
// Negative controls: every case and scene again with GL's textures shifted by a quarter (the
// same colours at the wrong coordinates) must fail the same comparison.
//
// Bound (docs/texgen-accuracy.md): per-channel |d| in 0..255; every case must reach
// mean(d) <= 0.1, at most 0.1 % of pixels with a channel d > 8, and PSNR >= 40 dB.
// Both sides sample only level 0 (LINEAR filters, no mips), so no mip-generation difference
// enters; what is left is float rounding of texture coordinates and edge pixels.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "gl_reference.h"
#include "reference_maps.h"
#include "render/camera.h"
#include "scene/gltf_loader.h"
#include "scene/procedural.h"
#include "support/image_compare.h"
#include "support/test_gpu.h"

namespace obscura::test {
namespace {

using scene::TexgenMode;

constexpr uint32_t kSize = 256;
constexpr double kMeanBound = 0.1;
constexpr double kOutlierBound = 0.001;
constexpr double kPsnrBound = 40.0;

// ---- meshes, counter-clockwise fronts (spheres from scene/procedural.h) ----

scene::Primitive torus(float major, float minor, int segments, int sides) {
    scene::Primitive p;
    for (int j = 0; j <= sides; ++j)
        for (int i = 0; i <= segments; ++i) {
            const float u = 2.0f * float(M_PI) * float(i) / float(segments);
            const float v = 2.0f * float(M_PI) * float(j) / float(sides);
            const glm::vec3 center(major * std::cos(u), 0, -major * std::sin(u));
            const glm::vec3 n(std::cos(v) * std::cos(u), std::sin(v), -std::cos(v) * std::sin(u));
            p.vertices.push_back({center + minor * n, n, {float(i) / float(segments), float(j) / float(sides)}});
        }
    for (int j = 0; j < sides; ++j)
        for (int i = 0; i < segments; ++i) {
            const uint32_t a = uint32_t(j * (segments + 1) + i), b = a + 1, c = a + uint32_t(segments + 1), d = c + 1;
            p.indices.insert(p.indices.end(), {a, b, c, b, d, c});
        }
    return scene::finishPrimitive(p);
}

// ---- textures: smooth colour with a few sharp lines, so coordinate errors show ----

scene::Image patternImage(uint32_t size) {
    return scene::rgba8Image(size, size, [size](uint32_t x, uint32_t y) {
        const bool line = x % 16 == 0 || y % 16 == 0;
        const bool mark = x < size / 4 && y < size / 8; // top-left marker: shows orientation
        uint8_t r = uint8_t(40 + 200 * x / size), g = uint8_t(40 + 200 * y / size), b = uint8_t(((x / 8 + y / 8) % 2) ? 200 : 90);
        if (line) r = g = b = 20;
        if (mark) r = 255, g = 255, b = 255;
        return glm::u8vec4(r, g, b, uint8_t(line ? 128 : 255));
    });
}

// A sphere map picture: concentric rings and a hue by angle, rim colour outside the disc.
scene::Image sphereMapImage(uint32_t size) {
    return scene::rgba8Image(size, size, [size](uint32_t x, uint32_t y) {
        const float sx = 2.0f * (float(x) + 0.5f) / float(size) - 1.0f, sy = 2.0f * (float(y) + 0.5f) / float(size) - 1.0f;
        const float rad = std::sqrt(sx * sx + sy * sy), ang = std::atan2(sy, sx);
        if (rad > 1.0f) return glm::u8vec4(200, 200, 200, 255);
        return glm::u8vec4(uint8_t(127 + 120 * std::cos(ang)), uint8_t(127 + 120 * std::sin(ang)),
                           uint8_t(std::fmod(rad * 6.0f, 1.0f) < 0.15f ? 30 : 220), 255);
    });
}

scene::Image cubeFaceImage(uint32_t size, int face) {
    static const uint8_t colors[6][3] = {{230, 60, 60},  {60, 230, 230}, {60, 230, 60},
                                         {230, 60, 230}, {60, 60, 230},  {230, 230, 60}};
    return scene::rgba8Image(size, size, [size, face](uint32_t x, uint32_t y) {
        const bool line = x % 8 == 0 || y % 8 == 0;
        const bool mark = x < size / 4 && y < size / 4; // row 0, column 0 corner of each face
        const float shade = 0.5f + 0.5f * float(x + y) / float(2 * size);
        glm::u8vec4 c(0, 0, 0, 255);
        for (int k = 0; k < 3; ++k) c[k] = uint8_t(float(colors[face][k]) * shade);
        if (line) c.r = c.g = c.b = 30;
        if (mark) c.r = c.g = c.b = 250;
        return c;
    });
}

// ---- the cases ----

struct DiffCase {
    std::string name;
    std::function<scene::Primitive()> mesh;
    glm::mat4 model{1};
    scene::TexgenExtension texgen;
    glm::vec4 baseColor{1};
    enum class Texture { Pattern, SphereMap, Cube } texture = Texture::Pattern;
    int wrap = 10497; // glTF sampler wrap for 2D textures
    bool orthographic = false;
};

void PrintTo(const DiffCase& c, std::ostream* os) { *os << c.name; }

scene::TexgenExtension texgenOf(std::array<TexgenMode, 4> modes, std::array<glm::dvec4, 4> planes,
                                scene::EyePlaneSpace space = scene::EyePlaneSpace::Eye,
                                scene::Combine combine = scene::Combine::Modulate, glm::dmat4 textureMatrix = glm::dmat4(1)) {
    scene::TexgenExtension t;
    for (int c = 0; c < 4; ++c) t.coords[size_t(c)] = {modes[size_t(c)], planes[size_t(c)]};
    t.eyePlaneSpace = space;
    t.combine = combine;
    t.textureMatrix = textureMatrix;
    return t;
}

std::vector<DiffCase> cases() {
    using M = TexgenMode;
    using scene::Combine;
    using scene::EyePlaneSpace;
    const glm::dvec4 none(0);
    std::vector<DiffCase> out;
    const glm::mat4 tilt = glm::rotate(glm::mat4(1), 0.6f, glm::vec3(1, 0, 0.3f));
    {
        DiffCase c{"ObjectLinearStripes", [] { return torus(1.0f, 0.45f, 64, 32); }, tilt};
        c.texgen = texgenOf({M::ObjectLinear, M::ObjectLinear, M::None, M::None},
                            {glm::dvec4(1.5, 0, 0.4, 0.1), glm::dvec4(0, 1.5, 0.7, 0.5), none, none});
        c.baseColor = {1.0f, 0.9f, 0.7f, 1.0f};
        out.push_back(c);
    }
    {
        DiffCase c{"EyeLinearEyeSpace", [] { return scene::uvSphere(1.2f, 48, 32); },
                   glm::rotate(glm::mat4(1), 0.8f, glm::vec3(0, 1, 0))};
        c.texgen = texgenOf({M::EyeLinear, M::EyeLinear, M::None, M::None},
                            {glm::dvec4(0.5, 0.1, 0, 0.5), glm::dvec4(-0.1, 0.5, 0.2, 0.5), none, none}, EyePlaneSpace::Eye,
                            Combine::Replace);
        out.push_back(c);
    }
    {
        DiffCase c{"EyeLinearWorldSpace", [] { return torus(1.0f, 0.45f, 64, 32); },
                   glm::translate(glm::mat4(1), glm::vec3(0.2f, -0.1f, 0.1f)) * tilt};
        c.texgen = texgenOf({M::EyeLinear, M::EyeLinear, M::None, M::None},
                            {glm::dvec4(0.8, 0, 0.3, 0.25), glm::dvec4(0, 0.2, 0.9, -0.1), none, none}, EyePlaneSpace::World,
                            Combine::Decal);
        c.baseColor = {0.3f, 0.5f, 0.9f, 1.0f};
        out.push_back(c);
    }
    {
        DiffCase c{"SphereMap", [] { return scene::uvSphere(1.2f, 64, 48); }, tilt};
        c.texgen = texgenOf({M::SphereMap, M::SphereMap, M::None, M::None}, {none, none, none, none});
        c.texture = DiffCase::Texture::SphereMap;
        c.wrap = 33071;
        out.push_back(c);
    }
    {
        DiffCase c{"SphereMapOnTorusAdd", [] { return torus(1.0f, 0.45f, 96, 48); }, tilt};
        c.texgen =
            texgenOf({M::SphereMap, M::SphereMap, M::None, M::None}, {none, none, none, none}, EyePlaneSpace::Eye, Combine::Add);
        c.baseColor = {0.2f, 0.1f, 0.0f, 1.0f};
        c.texture = DiffCase::Texture::SphereMap;
        c.wrap = 33071;
        out.push_back(c);
    }
    {
        // An orthographic camera: GL's texgen uses the eye position, not the projection, so u
        // still runs from the eye to each vertex (not along -z).
        DiffCase c{"SphereMapOrthographic", [] { return scene::uvSphere(1.2f, 64, 48); }, tilt};
        c.texgen = texgenOf({M::SphereMap, M::SphereMap, M::None, M::None}, {none, none, none, none});
        c.texture = DiffCase::Texture::SphereMap;
        c.wrap = 33071;
        c.orthographic = true;
        out.push_back(c);
    }
    {
        DiffCase c{"ReflectionMapCubeOrthographic", [] { return torus(1.0f, 0.5f, 96, 48); }, tilt};
        c.texgen = texgenOf({M::ReflectionMap, M::ReflectionMap, M::ReflectionMap, M::None}, {none, none, none, none});
        c.texture = DiffCase::Texture::Cube;
        c.orthographic = true;
        out.push_back(c);
    }
    {
        DiffCase c{"ReflectionMapCube", [] { return torus(1.0f, 0.5f, 96, 48); }, tilt};
        c.texgen = texgenOf({M::ReflectionMap, M::ReflectionMap, M::ReflectionMap, M::None}, {none, none, none, none});
        c.texture = DiffCase::Texture::Cube;
        out.push_back(c);
    }
    {
        // q = -1 after the texture matrix: the cube lookup direction is (s,t,r)/q, reversed.
        DiffCase c{"ReflectionMapCubeNegativeQ", [] { return torus(1.0f, 0.5f, 96, 48); }, tilt};
        glm::dmat4 flipQ(1.0);
        flipQ[3][3] = -1.0;
        c.texgen = texgenOf({M::ReflectionMap, M::ReflectionMap, M::ReflectionMap, M::None}, {none, none, none, none},
                            EyePlaneSpace::Eye, Combine::Modulate, flipQ);
        c.texture = DiffCase::Texture::Cube;
        out.push_back(c);
    }
    {
        // Non-uniform scale: the normal matrix must be the inverse transpose (GL's).
        DiffCase c{"NormalMapCubeNonUniformScale", [] { return scene::uvSphere(1.0f, 64, 48); },
                   tilt * glm::scale(glm::mat4(1), glm::vec3(1.5f, 0.7f, 1.0f))};
        c.texgen = texgenOf({M::NormalMap, M::NormalMap, M::NormalMap, M::None}, {none, none, none, none}, EyePlaneSpace::Eye,
                            Combine::Modulate, glm::rotate(glm::dmat4(1), 0.4, glm::dvec3(0, 0, 1)));
        c.texture = DiffCase::Texture::Cube;
        out.push_back(c);
    }
    {
        // A projector: (s,t,r,q) = the world position (eye-linear, world planes), and the texture
        // matrix bias * projection * projectorView makes q the projector's depth.
        const glm::dmat4 bias =
            glm::translate(glm::dmat4(1), glm::dvec3(0.5, 0.5, 0.5)) * glm::scale(glm::dmat4(1), glm::dvec3(0.5, 0.5, 0.5));
        const glm::dmat4 projector = bias * glm::perspectiveRH_NO(0.7, 1.0, 0.5, 20.0) *
                                     glm::lookAtRH(glm::dvec3(2.5, 3.0, 2.0), glm::dvec3(0), glm::dvec3(0, 1, 0));
        DiffCase c{"ProjectiveQ", [] { return torus(1.0f, 0.5f, 96, 48); }, tilt};
        c.texgen = texgenOf({M::EyeLinear, M::EyeLinear, M::EyeLinear, M::EyeLinear},
                            {glm::dvec4(1, 0, 0, 0), glm::dvec4(0, 1, 0, 0), glm::dvec4(0, 0, 1, 0), glm::dvec4(0, 0, 0, 1)},
                            EyePlaneSpace::World, Combine::Modulate, projector);
        c.wrap = 33071;
        out.push_back(c);
    }
    return out;
}

scene::Scene buildScene(const DiffCase& c) {
    scene::Scene s;
    s.source = "in-memory texgen case " + c.name;
    scene::Mesh mesh;
    mesh.primitives.push_back(c.mesh());
    mesh.primitives.back().material = 0;
    s.meshes.push_back(mesh);
    s.instances.push_back({0, 0, c.model});
    scene::Material m;
    m.unlit = true;
    m.baseColorFactor = c.baseColor;
    m.texgen = c.texgen;
    switch (c.texture) {
    case DiffCase::Texture::Pattern:
    case DiffCase::Texture::SphereMap:
        s.images.push_back(c.texture == DiffCase::Texture::Pattern ? patternImage(64) : sphereMapImage(128));
        s.samplers.push_back({9729, 9729, c.wrap, c.wrap}); // LINEAR, LINEAR: level 0 only
        s.textures.push_back({0, 0});
        m.texgen->source.kind = scene::TextureSourceKind::Texture2D;
        m.texgen->source.texture = 0;
        break;
    case DiffCase::Texture::Cube:
        for (int f = 0; f < 6; ++f) {
            s.images.push_back(cubeFaceImage(32, f));
            m.texgen->source.faces[size_t(f)] = f;
        }
        s.samplers.push_back({9729, 9729, 33071, 33071});
        m.texgen->source.kind = scene::TextureSourceKind::Cube;
        m.texgen->source.cubeSampler = 0;
        break;
    }
    s.materials.push_back(m);
    scene::Camera cam = scene::cameraLookingAt({1.2f, 1.6f, 4.2f}, glm::vec3(0), 0.9f, 0.5f, 20.0f);
    if (c.orthographic) {
        cam.type = scene::Camera::Type::Orthographic;
        cam.xmag = cam.ymag = 1.8f;
    }
    s.cameras.push_back(cam);
    s.boundsMin = glm::vec3(-2);
    s.boundsMax = glm::vec3(2);
    return s;
}

// `img` shifted circularly by a quarter of its width and height plus a texel (8-bit or float):
// the same colours at the wrong coordinates, for negative controls. Unlike a mirror image it
// differs from symmetric pictures (a projector's crosshair), and the extra texel keeps it
// different from patterns that repeat four times across (bricks).
scene::Image shiftedByAQuarter(const scene::Image& img) {
    scene::Image out = img;
    const uint32_t dx = img.width / 4 + 1, dy = img.height / 4 + 1;
    for (uint32_t y = 0; y < img.height; ++y)
        for (uint32_t x = 0; x < img.width; ++x)
            for (int c = 0; c < 4; ++c) {
                const size_t to = (size_t(y) * img.width + x) * 4 + size_t(c),
                             from = (size_t((y + dy) % img.height) * img.width + (x + dx) % img.width) * 4 + size_t(c);
                if (img.isHdr())
                    out.rgba32f[to] = img.rgba32f[from];
                else
                    out.rgba8[to] = img.rgba8[from];
            }
    return out;
}

// ---- the OSMesa side: tools/gl_reference ----

// Legacy GL through OSMesa; returns the image row 0 = top, as Obscura's.
// `swapEyePlaneSpace` gives the eye planes under the other modelview (a deliberate mistake,
// to show the comparison catches a wrong eye-plane transform).
// Generated maps are computed on the CPU (tools/gl_reference/reference_maps.h). `shiftTextures`
// shifts every texture GL is given by a quarter: the negative control each comparison must fail.
Rgba8Image renderWithGl(const scene::Scene& s, bool swapEyePlaneSpace = false, ColorMode color = ColorMode::Legacy,
                        bool shiftTextures = false) {
    gl_reference::Options o;
    o.color = color;
    o.width = o.height = kSize;
    o.view = cameraView(s, -1, 1.0f);
    // What the renderer clears to without an environment (docs/scene-format.md): legacy GL's
    // black (the harness's default), sRGB 0.05 grey (linear; the sRGB framebuffer encodes it).
    if (color == ColorMode::Srgb) o.clearColor = {0.05f, 0.05f, 0.05f, 1.0f};
    o.eyePlanesUnderOtherModelview = swapEyePlaneSpace;
    o.generatedMaps = gl_reference::referenceMaps(s, o.view);
    if (!shiftTextures) return gl_reference::renderWithGl(s, o);
    scene::Scene shifted = s;
    for (auto& img : shifted.images) img = shiftedByAQuarter(img);
    for (auto& [map, images] : o.generatedMaps)
        for (auto& img : images.images) img = shiftedByAQuarter(img);
    return gl_reference::renderWithGl(shifted, o);
}

CompareResult compareWithGl(const Rgba8Image& obscura, const Rgba8Image& gl) {
    CompareTolerance tol;
    tol.meanTolerance = kMeanBound;
    tol.outlierShare = kOutlierBound;
    return compareImages(obscura, gl, tol);
}

// Obscura's side of every comparison: the scene at kSize in the given colour mode.
class OsmesaComparison : public GpuTest {
protected:
    Rgba8Image renderWithObscura(const scene::Scene& s, ColorMode color = ColorMode::Legacy) {
        RenderSettings settings;
        settings.width = settings.height = kSize;
        settings.color = color;
        return render(s, settings).image;
    }
};

// Writes the Obscura, GL (and diff) pictures of a comparison as <base>_*.png.
void writeComparison(const std::string& base, const Rgba8Image& obscura, const Rgba8Image& gl, bool diff = true) {
    writePng(base + "_obscura.png", obscura);
    writePng(base + "_gl.png", gl);
    if (diff) writePng(base + "_diff.png", diffImage(obscura, gl));
}

class TexgenMatchesFixedFunctionGl : public OsmesaComparison, public ::testing::WithParamInterface<DiffCase> {};

TEST_P(TexgenMatchesFixedFunctionGl, PixelByPixel) {
    const DiffCase& c = GetParam();
    const scene::Scene s = buildScene(c);
    const Rgba8Image obscura = renderWithObscura(s);
    const Rgba8Image reference = renderWithGl(s);
    const CompareResult cmp = compareWithGl(obscura, reference);
    std::cout << "[texgen vs OSMesa] " << c.name << ": " << cmp.describe() << "\n";
    const std::string base = outputDir() + "/texgen_osmesa_" + c.name;
    writeComparison(base, obscura, reference);
    EXPECT_GT(nonBackgroundShare(reference), 0.15) << "the GL render should show the object";
    EXPECT_GT(nonBackgroundShare(obscura), 0.15) << "the Obscura render should show the object";
    EXPECT_TRUE(cmp.passed) << cmp.describe() << " (bound: mean <= " << kMeanBound << ", outliers <= " << kOutlierBound * 100
                            << " %); images in " << base << "_*.png";
    EXPECT_GE(cmp.psnr, kPsnrBound) << cmp.describe();
}

TEST_P(TexgenMatchesFixedFunctionGl, FailsAgainstGlWithTheTextureShifted) {
    // The negative control of PixelByPixel: the same colours at shifted coordinates.
    const DiffCase& c = GetParam();
    const scene::Scene s = buildScene(c);
    const CompareResult cmp = compareWithGl(renderWithObscura(s), renderWithGl(s, false, ColorMode::Legacy, true));
    std::cout << "[texgen vs OSMesa] " << c.name << ", GL's texture shifted by a quarter: " << cmp.describe() << "\n";
    EXPECT_FALSE(cmp.passed) << c.name << ": " << cmp.describe();
    EXPECT_LT(cmp.psnr, kPsnrBound) << c.name;
}

class TexgenDifferentialTest : public OsmesaComparison {};

TEST_F(TexgenDifferentialTest, CatchesEyePlanesGivenUnderTheWrongModelview) {
    // The same comparison must fail when GL's eye planes are specified under the other
    // modelview (identity instead of the view, or the reverse): the test can see that mistake.
    for (const DiffCase& c : cases()) {
        if (c.name != "EyeLinearWorldSpace" && c.name != "EyeLinearEyeSpace") continue;
        const scene::Scene s = buildScene(c);
        const CompareResult cmp = compareWithGl(renderWithObscura(s), renderWithGl(s, true));
        std::cout << "[texgen vs OSMesa] " << c.name << " with swapped eye-plane space: " << cmp.describe() << "\n";
        EXPECT_FALSE(cmp.passed) << c.name << ": " << cmp.describe();
        EXPECT_LT(cmp.psnr, kPsnrBound) << c.name;
    }
}

TEST_F(TexgenDifferentialTest, SrgbColourModeMatchesGlWithSrgbTexturesAndFramebuffer) {
    // sRGB mode: colour textures decoded when sampled, the target encoded on write; GL does
    // the same with GL_SRGB8_ALPHA8 textures and GL_FRAMEBUFFER_SRGB.
    for (const DiffCase& c : cases()) {
        if (c.name != "ObjectLinearStripes" && c.name != "ReflectionMapCube") continue;
        const scene::Scene s = buildScene(c);
        const Rgba8Image obscura = renderWithObscura(s, ColorMode::Srgb);
        const Rgba8Image reference = renderWithGl(s, false, ColorMode::Srgb);
        const CompareResult cmp = compareWithGl(obscura, reference);
        std::cout << "[texgen vs OSMesa] " << c.name << " in sRGB mode: " << cmp.describe() << "\n";
        const std::string base = outputDir() + "/texgen_osmesa_srgb_" + c.name;
        writeComparison(base, obscura, reference, false);
        EXPECT_GT(nonBackgroundShare(reference), 0.15);
        EXPECT_TRUE(cmp.passed) << c.name << ": " << cmp.describe() << "; images in " << base << "_*.png";
        EXPECT_GE(cmp.psnr, kPsnrBound) << c.name;
        // And the legacy GL picture differs from the sRGB one: the mode reached GL.
        EXPECT_LT(compareWithGl(renderWithGl(s), reference).psnr, kPsnrBound) << c.name;
    }
}

// ---- the texgen scenes of scenes/, unlit, against GL ----

// scenes/texgen_*.gltf, found at run time, so new scenes join.
std::vector<std::string> texgenSceneFiles() {
    std::vector<std::string> out;
    const std::filesystem::path dir = sourcePath("scenes");
    if (!std::filesystem::exists(dir)) return out;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        if (name.rfind("texgen_", 0) == 0 && e.path().extension() == ".gltf") out.push_back(name);
    }
    std::sort(out.begin(), out.end());
    return out;
}

class TexgenSceneMatchesFixedFunctionGl : public OsmesaComparison, public ::testing::WithParamInterface<std::string> {};

TEST_P(TexgenSceneMatchesFixedFunctionGl, UnlitPixelByPixel) {
    scene::Scene s = scene::loadScene(sourcePath("scenes/" + GetParam()));
    for (auto& m : s.materials) {
        // Unlit, and only the texgen unit: what the fixed-function comparison covers.
        m.unlit = true;
        m.baseColorTexture = {};
        m.alphaMode = scene::AlphaMode::Opaque;
        m.bump.reset();
        m.textureShading.reset();
    }
    const Rgba8Image obscura = renderWithObscura(s);
    const Rgba8Image reference = renderWithGl(s);
    const CompareResult cmp = compareWithGl(obscura, reference);
    std::cout << "[texgen vs OSMesa] scene " << GetParam() << " (unlit): " << cmp.describe() << "\n";
    const std::string base = outputDir() + "/texgen_osmesa_scene_" + std::filesystem::path(GetParam()).stem().string();
    writeComparison(base, obscura, reference);
    EXPECT_GT(nonBackgroundShare(reference), 0.05) << "the GL render should show the scene";
    EXPECT_TRUE(cmp.passed) << cmp.describe() << "; images in " << base << "_*.png";
    EXPECT_GE(cmp.psnr, kPsnrBound) << cmp.describe();
    // Negative control: GL's textures (the CPU-made maps included) shifted by a quarter.
    const CompareResult wrong = compareWithGl(obscura, renderWithGl(s, false, ColorMode::Legacy, true));
    std::cout << "[texgen vs OSMesa] scene " << GetParam() << ", GL's textures shifted by a quarter: " << wrong.describe()
              << "\n";
    EXPECT_FALSE(wrong.passed) << "the shifted control must fail: " << wrong.describe();
}

INSTANTIATE_TEST_SUITE_P(Scenes, TexgenSceneMatchesFixedFunctionGl, ::testing::ValuesIn(texgenSceneFiles()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                             std::string n = std::filesystem::path(info.param).stem().string();
                             for (char& ch : n)
                                 if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                             return n;
                         });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(TexgenSceneMatchesFixedFunctionGl);

INSTANTIATE_TEST_SUITE_P(Cases, TexgenMatchesFixedFunctionGl, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<DiffCase>& info) { return info.param.name; });

} // namespace
} // namespace obscura::test
