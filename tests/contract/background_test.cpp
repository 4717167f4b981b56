// OBSCURA_environment.background against references the renderer did not produce: the
// "environment" background against the contract's sky formula evaluated in double precision
// in each pixel's view direction, and against the equirect and cube-face images it comes
// from (bilinear lookups computed here); colour backgrounds and the defaults of each colour
// mode against their values. Each oracle comparison has a negative control that must fail.
#include <algorithm>
#include <array>
#include <cstdio>
#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "contract/contract_scenes.h"
#include "support/expect_input_error.h"
#include "support/test_gpu.h"
#include "util/error.h"

namespace obscura::test {
namespace {

constexpr uint32_t kWidth = 320, kHeight = 240;
constexpr double kYfov = 1.0;
const glm::dmat3 kTilted = cameraRotation(-25.0, 20.0, 12.0);
const glm::dvec3 kBehindTheCamera(0.0, 0.0, 20.0); // the box, out of view: every pixel is background

// The analytic sky (docs/scene-format.md), linear RGB, for a unit world direction.
glm::dvec3 skyFormula(glm::dvec3 d, glm::dvec3 sun) {
    const glm::dvec3 zenith(0.10, 0.30, 0.80), horizon(0.70, 0.80, 0.95), ground(0.30, 0.25, 0.20);
    if (glm::dot(d, sun) >= std::cos(glm::radians(2.0))) return {10.0, 9.5, 8.0};
    if (d.y >= 0) return horizon + (zenith - horizon) * std::sqrt(d.y);
    return horizon + (ground - horizon) * std::min(1.0, -8.0 * d.y);
}
const glm::dvec3 kDefaultSun = glm::normalize(glm::dvec3(0.4, 0.6, -0.7));

// 8-bit value expected at a pixel, or nothing where the reference is not defined there.
using Reference = std::function<std::optional<glm::dvec3>(glm::dvec3 direction)>;

struct Agreement {
    size_t compared = 0, failed = 0;
    double maxError = 0; // in 8-bit steps
};

Agreement compare(const Rgba8Image& image, const glm::dmat3& camera, const Reference& reference, double tolerance) {
    Agreement a;
    for (uint32_t y = 0; y < image.height; ++y)
        for (uint32_t x = 0; x < image.width; ++x) {
            const auto expected = reference(pixelDirection(camera, kYfov, image.width, image.height, x, y));
            if (!expected) continue;
            const uint8_t* p = &image.pixels[(size_t(y) * image.width + x) * 4];
            double worst = 0;
            for (int c = 0; c < 3; ++c) worst = std::max(worst, std::fabs(double(p[c]) - (*expected)[c]));
            a.compared++;
            a.failed += worst > tolerance;
            a.maxError = std::max(a.maxError, worst);
        }
    std::printf("  compared %zu pixels, %zu beyond %.0f/255, max error %.2f/255\n", a.compared, a.failed, tolerance, a.maxError);
    return a;
}

// The sky as an sRGB-encoded 8-bit value, away from the sun disc's edge (the pixel footprint,
// 0.2 degrees here, straddles it there).
Reference skyReference(glm::dvec3 sun, bool srgb) {
    return [sun, srgb](glm::dvec3 d) -> std::optional<glm::dvec3> {
        const double angle = glm::degrees(std::acos(std::clamp(glm::dot(d, sun), -1.0, 1.0)));
        if (std::fabs(angle - 2.0) < 0.2) return std::nullopt;
        const glm::dvec3 c = skyFormula(d, sun);
        glm::dvec3 out;
        for (int i = 0; i < 3; ++i) out[i] = 255.0 * (srgb ? srgbEncode(c[i]) : std::clamp(c[i], 0.0, 1.0));
        return out;
    };
}

// Bilinear lookup of an 8-bit image at texture coordinates (s, t), row 0 at t = 0, as Vulkan
// filters level 0 (texel centres at half-integers); wrapS repeats, else clamps.
glm::dvec3 bilinear(const Rgba8Image& img, double s, double t, bool wrapS) {
    const double x = s * img.width - 0.5, y = t * img.height - 0.5;
    const double x0 = std::floor(x), y0 = std::floor(y), fx = x - x0, fy = y - y0;
    auto texel = [&](int64_t i, int64_t j) {
        const int64_t w = img.width, h = img.height;
        i = wrapS ? ((i % w) + w) % w : std::clamp<int64_t>(i, 0, w - 1);
        j = std::clamp<int64_t>(j, 0, h - 1);
        const uint8_t* p = &img.pixels[size_t(j * w + i) * 4];
        return glm::dvec3(p[0], p[1], p[2]);
    };
    const auto i0 = int64_t(x0), j0 = int64_t(y0);
    return glm::mix(glm::mix(texel(i0, j0), texel(i0 + 1, j0), fx), glm::mix(texel(i0, j0 + 1), texel(i0 + 1, j0 + 1), fx), fy);
}

// GL's cube-face selection (OpenGL 2.1, table 3.21): face index (+X -X +Y -Y +Z -Z), (s, t).
std::pair<int, glm::dvec2> cubeFace(glm::dvec3 d) {
    const glm::dvec3 a = glm::abs(d);
    int face = 0;
    double sc = 0, tc = 0, ma = 0;
    if (a.x >= a.y && a.x >= a.z) {
        face = d.x > 0 ? 0 : 1;
        sc = d.x > 0 ? -d.z : d.z;
        tc = -d.y;
        ma = a.x;
    } else if (a.y >= a.z) {
        face = d.y > 0 ? 2 : 3;
        sc = d.x;
        tc = d.y > 0 ? d.z : -d.z;
        ma = a.y;
    } else {
        face = d.z > 0 ? 4 : 5;
        sc = d.z > 0 ? d.x : -d.x;
        tc = -d.y;
        ma = a.z;
    }
    return {face, {(sc / ma + 1) / 2, (tc / ma + 1) / 2}};
}

class Background : public GpuTest {
protected:
    Rendered renderScene(const std::string& file, ColorMode color, std::optional<scene::Background> option = {}) {
        RenderSettings settings;
        settings.width = kWidth;
        settings.height = kHeight;
        settings.color = color;
        settings.background = option;
        Rendered r = render(scene::loadScene(file), settings);
        writePng(std::filesystem::path(file).parent_path() / "render.png", r.image);
        return r;
    }
};

TEST_F(Background, EnvironmentIsTheSkyFormulaInEachPixelsDirection) {
    // sRGB mode with a source and no background field: the environment is the default.
    ContractScene s("background_sky", kTilted, kYfov, double(kWidth) / kHeight, kBehindTheCamera);
    s.environment({{"source", {{"procedural", "sky"}}}});
    const Rendered r = renderScene(s.write(), ColorMode::Srgb);
    EXPECT_TRUE(r.plan.drawsEnvironmentBackground());

    const Agreement a = compare(r.image, kTilted, skyReference(kDefaultSun, true), 2.0);
    EXPECT_GT(a.compared, size_t(kWidth * kHeight * 0.95));
    EXPECT_EQ(a.failed, 0u) << "max error " << a.maxError << " of 255";
    // The view shows the sun, sky and ground: the comparison sees every branch of the formula.
    size_t sun = 0, ground = 0;
    for (uint32_t y = 0; y < kHeight; ++y)
        for (uint32_t x = 0; x < kWidth; ++x) {
            const glm::dvec3 d = pixelDirection(kTilted, kYfov, kWidth, kHeight, x, y);
            sun += glm::dot(d, kDefaultSun) > std::cos(glm::radians(1.8));
            ground += d.y < -0.01;
        }
    EXPECT_GT(sun, 20u);
    EXPECT_GT(ground, 200u);

    // Negative control: the camera one degree steeper, or the sky seen in eye space, must fail.
    const Agreement steeper = compare(r.image, cameraRotation(-25.0, 21.0, 12.0), skyReference(kDefaultSun, true), 2.0);
    EXPECT_GT(steeper.failed, steeper.compared / 5) << "a one-degree tilt went unnoticed";
    const Agreement eyeSpace = compare(r.image, glm::dmat3(1.0), skyReference(kDefaultSun, true), 2.0);
    EXPECT_GT(eyeSpace.failed, eyeSpace.compared / 5);
}

TEST_F(Background, EnvironmentFollowsTheFirstDirectionalLightsSun) {
    ContractScene s("background_sky_light", kTilted, kYfov, double(kWidth) / kHeight, kBehindTheCamera);
    s.environment({{"source", {{"procedural", "sky"}}}, {"background", "environment"}});
    // A directional light shining along -d: the sun is at d (upper left of the view here).
    const glm::dvec3 sun = glm::normalize(kTilted * glm::dvec3(-0.3, 0.25, -1.0));
    s.doc["extensionsUsed"].push_back("KHR_lights_punctual");
    s.doc["extensions"]["KHR_lights_punctual"] = {{"lights", {{{"type", "directional"}}}}};
    // glTF directional lights shine along their node's -Z: rotate -Z onto -sun.
    const glm::dvec3 z = sun, x = glm::normalize(glm::cross(glm::dvec3(0, 1, 0), z)), y = glm::cross(z, x);
    s.doc["nodes"].push_back(
        {{"matrix", matrixJson(glm::dmat3(x, y, z), {0, 0, 0})}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
    s.doc["scenes"][0]["nodes"].push_back(int(s.doc["nodes"].size() - 1));
    const Rendered r = renderScene(s.write(), ColorMode::Legacy);
    const Agreement a = compare(r.image, kTilted, skyReference(sun, false), 2.0);
    EXPECT_GT(a.compared, size_t(kWidth * kHeight * 0.95));
    EXPECT_EQ(a.failed, 0u) << "max error " << a.maxError << " of 255";
    const Agreement defaultSun = compare(r.image, kTilted, skyReference(kDefaultSun, false), 2.0);
    EXPECT_GT(defaultSun.failed, 50u) << "the default sun's disc would have matched too";
}

TEST_F(Background, EnvironmentIsTheEquirectImageInEachPixelsDirection) {
    ContractScene s("background_equirect", kTilted, kYfov, double(kWidth) / kHeight, kBehindTheCamera);
    const Rgba8Image equirect = hashedImage(64, 32, 7);
    const int image = s.image("equirect.png", equirect);
    s.environment({{"source", {{"equirect", {{"image", image}}}}}, {"background", "environment"}});
    const Rendered r = renderScene(s.write(), ColorMode::Legacy); // legacy: the image's bytes as they are
    // u = 1/2 + atan2(x, -z) / 2pi, v = acos(y) / pi (docs/scene-format.md); away from the poles.
    auto reference = [&](double uOffset) {
        return [&, uOffset](glm::dvec3 d) -> std::optional<glm::dvec3> {
            if (std::fabs(d.y) > 0.98) return std::nullopt;
            const double u = 0.5 + std::atan2(d.x, -d.z) / (2 * M_PI) + uOffset, v = std::acos(d.y) / M_PI;
            return bilinear(equirect, u, v, true);
        };
    };
    const Agreement a = compare(r.image, kTilted, reference(0.0), 2.0);
    EXPECT_GT(a.compared, size_t(kWidth * kHeight * 0.95));
    EXPECT_EQ(a.failed, 0u) << "max error " << a.maxError << " of 255";
    const Agreement shifted = compare(r.image, kTilted, reference(0.5 / 64), 2.0); // half a texel round
    EXPECT_GT(shifted.failed, shifted.compared / 5);
}

TEST_F(Background, EnvironmentIsTheCubeFacesInEachPixelsDirection) {
    ContractScene s("background_cube_faces", kTilted, kYfov, double(kWidth) / kHeight, kBehindTheCamera);
    std::array<Rgba8Image, 6> faces;
    nlohmann::json indices = nlohmann::json::array();
    for (int f = 0; f < 6; ++f) {
        faces[size_t(f)] = hashedImage(16, 16, 100 + uint32_t(f));
        indices.push_back(s.image("face" + std::to_string(f) + ".png", faces[size_t(f)]));
    }
    s.environment({{"source", {{"cubeFaces", indices}}}});
    // Legacy mode defaults to black; the option asks for the environment.
    const Rendered r = renderScene(s.write(), ColorMode::Legacy, scene::Background{scene::Background::Kind::Environment, {}});
    auto reference = [&](bool swapFaces) {
        return [&, swapFaces](glm::dvec3 d) -> std::optional<glm::dvec3> {
            auto [face, st] = cubeFace(d);
            const double margin = 1.5 / 16; // seamless filtering reads the next face there
            if (st.x < margin || st.y < margin || st.x > 1 - margin || st.y > 1 - margin) return std::nullopt;
            if (swapFaces) face ^= 1; // +X for -X and so on
            return bilinear(faces[size_t(face)], st.x, st.y, false);
        };
    };
    const Agreement a = compare(r.image, kTilted, reference(false), 2.0);
    EXPECT_GT(a.compared, size_t(kWidth * kHeight * 0.6));
    EXPECT_EQ(a.failed, 0u) << "max error " << a.maxError << " of 255";
    const Agreement swapped = compare(r.image, kTilted, reference(true), 2.0);
    EXPECT_GT(swapped.failed, swapped.compared / 5);
}

// The box straight ahead of the camera with an unlit red material of the given alpha (blended
// below 1) over the sky background, in legacy colour (8-bit values blended as they are). Each
// pixel must be the sky, or where the box covers it the box's colour over the sky:
// red * alpha + sky * (1 - alpha) (the blend equation of glTF's BLEND mode), within 2/255.
struct Coverage {
    size_t box = 0, sky = 0, neither = 0;
};
Coverage boxOverSky(const Rgba8Image& image, double alpha) {
    Coverage c;
    const Reference sky = skyReference(kDefaultSun, false);
    for (uint32_t y = 0; y < image.height; ++y)
        for (uint32_t x = 0; x < image.width; ++x) {
            const auto behind = sky(pixelDirection(kTilted, kYfov, image.width, image.height, x, y));
            if (!behind) continue; // the sun disc's edge
            const glm::dvec3 over = glm::dvec3(255.0 * alpha, 0.0, 0.0) + *behind * (1.0 - alpha);
            const uint8_t* p = &image.pixels[(size_t(y) * image.width + x) * 4];
            auto near = [&](const glm::dvec3& v) {
                for (int k = 0; k < 3; ++k)
                    if (std::fabs(double(p[k]) - v[k]) > 2.0) return false;
                return true;
            };
            if (near(over))
                c.box++;
            else if (near(*behind))
                c.sky++;
            else
                c.neither++;
        }
    std::printf("  alpha %.2f: %zu box pixels, %zu sky, %zu neither\n", alpha, c.box, c.sky, c.neither);
    return c;
}

TEST_F(Background, OpaqueGeometryCoversItAndBlendedGeometryShowsItThrough) {
    // The environment is drawn after the opaque meshes where they left the cleared depth, and
    // before the blended ones: a box in front must hide it when opaque and show it through
    // when blended, whatever the order of the scene pass.
    const glm::dvec3 ahead = kTilted * glm::dvec3(0.0, 0.0, -3.0);
    for (const double alpha : {1.0, 0.5}) {
        ContractScene s(alpha < 1 ? "background_blended_box" : "background_opaque_box", kTilted, kYfov, double(kWidth) / kHeight,
                        ahead);
        s.environment({{"source", {{"procedural", "sky"}}}, {"background", "environment"}});
        s.doc["extensionsUsed"].push_back("KHR_materials_unlit");
        auto& material = s.doc["materials"][0];
        material["extensions"]["KHR_materials_unlit"] = nlohmann::json::object();
        material["pbrMetallicRoughness"]["baseColorFactor"] = {1.0, 0.0, 0.0, alpha};
        if (alpha < 1) material["alphaMode"] = "BLEND";
        const Rendered r = renderScene(s.write(), ColorMode::Legacy);
        const Coverage c = boxOverSky(r.image, alpha);
        // The unit box at distance 3 spans about a fifth of the 1-radian field of view: several
        // percent of the pixels, every other pixel the sky.
        EXPECT_GT(c.box, size_t(kWidth * kHeight / 50)) << "the box is missing (alpha " << alpha << ")";
        EXPECT_GT(c.sky, size_t(kWidth * kHeight / 2));
        EXPECT_EQ(c.neither, 0u) << "pixels neither sky nor box over sky (alpha " << alpha << ")";
        // Negative control: the other alpha's colour is not what the box shows.
        EXPECT_EQ(boxOverSky(r.image, alpha < 1 ? 1.0 : 0.5).box, 0u);
    }
}

// Every pixel of an image equal to one colour (8-bit), within `tolerance`.
size_t pixelsOtherThan(const Rgba8Image& img, std::array<int, 4> rgba, int tolerance = 0) {
    size_t n = 0;
    for (size_t p = 0; p < img.pixels.size(); p += 4)
        for (int c = 0; c < 4; ++c)
            if (std::abs(int(img.pixels[p + size_t(c)]) - rgba[size_t(c)]) > tolerance) {
                n++;
                break;
            }
    return n;
}

TEST_F(Background, DefaultsOfEachColourMode) {
    // No environment at all: legacy clears to GL's black with alpha 1, sRGB to 0.05 grey (sRGB 63).
    ContractScene plain("background_plain", kTilted, kYfov, double(kWidth) / kHeight, kBehindTheCamera);
    const std::string file = plain.write();
    EXPECT_EQ(pixelsOtherThan(renderScene(file, ColorMode::Legacy).image, {0, 0, 0, 255}), 0u);
    EXPECT_EQ(pixelsOtherThan(renderScene(file, ColorMode::Srgb).image, {63, 63, 63, 255}), 0u);
    // An environment without a source (stripes need none): sRGB stays grey.
    ContractScene stripes("background_no_source", kTilted, kYfov, double(kWidth) / kHeight, kBehindTheCamera);
    stripes.environment({{"stripes", {{"size", 16}}}});
    EXPECT_EQ(pixelsOtherThan(renderScene(stripes.write(), ColorMode::Srgb).image, {63, 63, 63, 255}), 0u);
    // Negative control: the black image is not grey.
    EXPECT_EQ(pixelsOtherThan(renderScene(file, ColorMode::Legacy).image, {63, 63, 63, 255}), size_t(kWidth * kHeight));
}

TEST_F(Background, ColourFromTheSceneAndFromTheOption) {
    ContractScene s("background_colour", kTilted, kYfov, double(kWidth) / kHeight, kBehindTheCamera);
    s.environment({{"source", {{"procedural", "sky"}}}, {"background", {0.2, 0.4, 0.6, 1.0}}});
    const std::string file = s.write();
    // Linear values: stored as they are in legacy mode, sRGB-encoded in sRGB mode.
    EXPECT_EQ(pixelsOtherThan(renderScene(file, ColorMode::Legacy).image, {51, 102, 153, 255}, 1), 0u);
    const std::array<int, 4> encoded{int(std::lround(255 * srgbEncode(0.2))), int(std::lround(255 * srgbEncode(0.4))),
                                     int(std::lround(255 * srgbEncode(0.6))), 255};
    EXPECT_EQ(pixelsOtherThan(renderScene(file, ColorMode::Srgb).image, encoded, 1), 0u);
    // The option overrides the scene: its colour, or the environment.
    const scene::Background red{scene::Background::Kind::Color, {1, 0, 0, 1}};
    EXPECT_EQ(pixelsOtherThan(renderScene(file, ColorMode::Legacy, red).image, {255, 0, 0, 255}), 0u);
    const Rendered env = renderScene(file, ColorMode::Legacy, scene::Background{scene::Background::Kind::Environment, {}});
    const Agreement a = compare(env.image, kTilted, skyReference(kDefaultSun, false), 2.0);
    EXPECT_EQ(a.failed, 0u) << "max error " << a.maxError;
    EXPECT_GT(pixelsOtherThan(env.image, {51, 102, 153, 255}, 1), size_t(kWidth * kHeight / 2));
}

TEST_F(Background, EnvironmentOptionWithoutASourceIsRefused) {
    ContractScene s("background_refused", kTilted, kYfov, double(kWidth) / kHeight, kBehindTheCamera);
    s.environment({{"phongMap", {{"size", 16}}}});
    const scene::Scene scene = scene::loadScene(s.write());
    PlanOptions options;
    options.background = scene::Background{scene::Background::Kind::Environment, {}};
    expectInputError([&] { (void)buildRenderPlan(scene, options); }, {"--background environment", "OBSCURA_environment.source"},
                     "the plan accepted an environment background without a source");
}

} // namespace
} // namespace obscura::test
