// Blinn bump mapping against the surface actually displaced: the bump-mapped normals of a flat
// grid must match the normals of a finely tessellated grid displaced by the same height field.
#include <cmath>

#include <gtest/gtest.h>

#include "effects/effect_scenes.h"
#include "support/direction_cube.h"
#include "support/image_compare.h"
#include "support/test_gpu.h"

namespace obscura::test {
namespace {

constexpr float kAmplitude = 0.02f; // height units (scale 1, texel value = height)
constexpr float kPi = 3.14159265358979f;

float height(float u, float v) { return kAmplitude * (0.5f + 0.5f * std::sin(2 * kPi * 2 * u) * std::sin(2 * kPi * 2 * v)); }

// d(height)/du, d(height)/dv, then the displaced surface (u - 1/2, 1/2 - v, h): S_u = (1, 0, h_u),
// S_v = (0, -1, h_v), n = S_u x S_v oriented to +Z.
glm::vec3 displacedNormal(float u, float v) {
    const float hu = kAmplitude * 0.5f * 2 * kPi * 2 * std::cos(2 * kPi * 2 * u) * std::sin(2 * kPi * 2 * v);
    const float hv = kAmplitude * 0.5f * 2 * kPi * 2 * std::sin(2 * kPi * 2 * u) * std::cos(2 * kPi * 2 * v);
    const glm::vec3 su(1, 0, hu), sv(0, -1, hv);
    glm::vec3 n = glm::cross(su, sv);
    if (n.z < 0) n = -n;
    return glm::normalize(n);
}

scene::Image heightImage(int size, float sign) {
    scene::Image img;
    img.width = img.height = uint32_t(size);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const float h = sign * height((x + 0.5f) / size, (y + 0.5f) / size);
            img.rgba32f.insert(img.rgba32f.end(), {h, h, h, 1.0f});
        }
    return img;
}

class BumpMapping : public GpuTest {
protected:
    RenderSettings settings() {
        RenderSettings s;
        s.width = s.height = 128;
        s.floatTarget = true;
        return s;
    }
    Rendered renderDebugNormals(const scene::Scene& scene) {
        // The debug output writes the shading normal, so both scenes are compared as normals.
        Rendered r;
        r.scene = scene;
        PlanOptions options;
        options.debug = DebugOutput::EyeNormal;
        r.plan = buildRenderPlan(r.scene, options);
        RenderOptions ro;
        ro.width = ro.height = 128;
        ro.floatTarget = true;
        SceneResources resources(context(), compiler(), r.scene, r.plan);
        FrameRenderer renderer(resources, ro);
        renderer.renderFrame();
        r.floatImage = renderer.readFloat();
        return r;
    }
    scene::Scene bumped(float sign) {
        scene::Material m;
        m.unlit = true;
        scene::Scene s = singlePrimitiveScene(grid(8), m);
        s.images.push_back(heightImage(256, sign));
        s.samplers.push_back({9729, 9729, 10497, 10497});
        s.textures.push_back({0, 0});
        s.materials[0].bump = scene::BumpExtension{0, 1.0f};
        return s;
    }
    // Mean angle in degrees between the normals of two renders over interior pixels.
    double meanAngle(const RgbaFloatImage& a, const RgbaFloatImage& b) {
        double sum = 0;
        int n = 0;
        for (uint32_t y = 8; y < a.height - 8; ++y)
            for (uint32_t x = 8; x < a.width - 8; ++x) {
                const float* p = &a.pixels[(size_t(y) * a.width + x) * 4];
                const float* q = &b.pixels[(size_t(y) * b.width + x) * 4];
                const glm::vec3 na = glm::normalize(glm::vec3(p[0], p[1], p[2]) * 2.0f - 1.0f);
                const glm::vec3 nb = glm::normalize(glm::vec3(q[0], q[1], q[2]) * 2.0f - 1.0f);
                sum += std::acos(std::clamp(double(glm::dot(na, nb)), -1.0, 1.0)) * 180.0 / M_PI;
                ++n;
            }
        return sum / n;
    }
};

TEST_F(BumpMapping, RaisedHeightMatchesTheDisplacedSurfacesNormals) {
    scene::Material plain;
    plain.unlit = true;
    Rendered truth = renderDebugNormals(singlePrimitiveScene(grid(256, height, displacedNormal), plain));
    Rendered bump = renderDebugNormals(bumped(1.0f));
    Rendered inverted = renderDebugNormals(bumped(-1.0f));
    Rendered flat = renderDebugNormals(singlePrimitiveScene(grid(8), plain));
    const double error = meanAngle(bump.floatImage, truth.floatImage);
    const double invertedError = meanAngle(inverted.floatImage, truth.floatImage);
    const double flatError = meanAngle(flat.floatImage, truth.floatImage);
    std::printf("mean normal error: bump %.5f deg, inverted height %.3f deg, no bump %.3f deg\n", error, invertedError,
                flatError);
    EXPECT_LT(error, 0.5) << "bump-mapped normals should match the displaced surface";
    EXPECT_GT(flatError, 3.0) << "the height field must tilt normals noticeably for this test to mean anything";
    EXPECT_GT(invertedError, 1.8 * flatError) << "an inverted height must tilt the normal the other way";
}

TEST_F(BumpMapping, DegenerateUvsAndHugeGradientsStayFinite) {
    scene::Scene s = bumped(1.0f);
    for (auto& v : s.meshes[0].primitives[0].vertices) v.uv0 = {0.3f, 0.3f}; // zero UV area everywhere
    Rendered degenerate = renderDebugNormals(s);
    scene::Scene steep = bumped(1.0f);
    steep.materials[0].bump->scale = 1e6f; // gradients of ~1e5 per UV unit
    Rendered huge = renderDebugNormals(steep);
    for (const Rendered* r : {&degenerate, &huge})
        for (float v : r->floatImage.pixels) ASSERT_TRUE(std::isfinite(v));
    // Degenerate UVs leave the normal unperturbed: (0,0,1) encodes to (0.5, 0.5, 1).
    const float* centre = &degenerate.floatImage.pixels[(64 * 128 + 64) * 4];
    EXPECT_NEAR(centre[2], 1.0f, 1e-4f);
}

TEST_F(BumpMapping, ABumpyMirrorReflectsItsBumps) {
    // A flat mirror with the height field (texgen REFLECTION_MAP per fragment, from the bumped
    // normal) against the displaced, finely tessellated surface with its true normals and no
    // bump, both reflecting the same cube whose faces encode their direction
    // (tests/support/direction_cube.h): the colour difference bounds the reflection's.
    // Bound: the bumped normals are within 0.5 degrees of the displaced ones on average (the test
    // above), the reflection turns by twice that, and a colour channel moves by at most half the
    // direction's change: 0.5 * 2 * 0.5 deg = 0.0087; the displaced surface's points lie up to
    // 0.02 nearer the eye, turning u by up to 0.02 * 0.5 / 4 = 0.0025 (0.0013 in colour); the
    // 8-bit faces add 0.002. Mean bound 0.012. A flat mirror misses by the whole tilt, which must
    // be well over the bound (2x) for the test to mean anything; the inverted height misses by
    // twice the tilt, so by 1.5x the flat mirror's error at least.
    auto mirror = [&](const scene::Primitive& p, std::optional<scene::BumpExtension> bump, const scene::Image* heights) {
        scene::Material m;
        m.unlit = true;
        scene::TexgenExtension tg;
        for (int c = 0; c < 3; ++c) tg.coords[size_t(c)].mode = scene::TexgenMode::ReflectionMap;
        tg.combine = scene::Combine::Replace;
        tg.source.kind = scene::TextureSourceKind::Cube;
        for (int f = 0; f < 6; ++f) tg.source.faces[size_t(f)] = f;
        tg.source.cubeSampler = 0;
        m.texgen = tg;
        scene::Scene s = singlePrimitiveScene(p, m);
        for (int f = 0; f < 6; ++f) s.images.push_back(directionCubeFace(64, f));
        s.samplers.push_back({9729, 9729, 33071, 33071});
        if (bump) {
            s.images.push_back(*heights);
            s.samplers.push_back({9729, 9729, 10497, 10497});
            s.textures.push_back({6, 1});
            bump->heightTexture = int(s.textures.size()) - 1;
            s.materials[0].bump = bump;
        }
        RenderSettings rs = settings();
        rs.color = ColorMode::Legacy; // the faces as stored
        return render(s, rs).floatImage;
    };
    const scene::Image raised = heightImage(256, 1.0f), sunk = heightImage(256, -1.0f);
    const RgbaFloatImage truth = mirror(grid(256, height, displacedNormal), std::nullopt, nullptr);
    const RgbaFloatImage bumped = mirror(grid(8), scene::BumpExtension{0, 1.0f}, &raised);
    const RgbaFloatImage inverted = mirror(grid(8), scene::BumpExtension{0, 1.0f}, &sunk);
    const RgbaFloatImage flat = mirror(grid(8), std::nullopt, nullptr);
    auto meanColourError = [](const RgbaFloatImage& a, const RgbaFloatImage& b) {
        double sum = 0;
        int n = 0;
        for (uint32_t y = 8; y < a.height - 8; ++y)
            for (uint32_t x = 8; x < a.width - 8; ++x)
                for (int c = 0; c < 3; ++c, ++n)
                    sum += std::fabs(a.pixels[(size_t(y) * a.width + x) * 4 + c] - b.pixels[(size_t(y) * a.width + x) * 4 + c]);
        return sum / n;
    };
    const double error = meanColourError(bumped, truth), invertedError = meanColourError(inverted, truth),
                 flatError = meanColourError(flat, truth);
    std::printf("bumpy mirror, mean colour error against the displaced mirror: bump %.5f, inverted %.5f, flat %.5f\n", error,
                invertedError, flatError);
    EXPECT_LT(error, 0.012) << "the bumpy mirror should reflect like the displaced surface";
    EXPECT_GT(flatError, 2 * 0.012) << "the bumps must show in the reflection for this test to mean anything";
    EXPECT_GT(invertedError, 1.5 * flatError) << "an inverted height must reflect the other way";
}

} // namespace
} // namespace obscura::test
