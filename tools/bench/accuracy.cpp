// The accuracy suite: each case renders an in-memory scene to an RGBA32F target and
// compares it with a per-pixel double-precision reference computed here from the exact geometry
// (ray against the analytic sphere or plane, for the same camera), then times the frame.
#include <cmath>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>

#include <glm/gtc/matrix_transform.hpp>

#include "bench.h"
#include "render/maps/map_passes.h"
#include "image/image_io.h"
#include "map_reference.h"
#include "pbr_reference.h"
#include "reflection_methods.h"
#include "scene/gltf_loader.h"
#include "scene/maps/image_based_light.h"

namespace obscura::bench {
namespace {

using scene::MapFormat;
using scene::TexgenMode;

const char* formatName(MapFormat f) { return f == MapFormat::RGBA8 ? "rgba8" : f == MapFormat::RGBA16F ? "rgba16f" : "rgba32f"; }

struct Reference {
    uint32_t width = 0, height = 0;
    std::vector<double> rgb;      // 3 a pixel
    std::vector<uint8_t> mask;    // where the reference is defined (before the rendered-coverage test)
    std::vector<uint8_t> nearSun; // environment: some sub-sample reflects to within 4 degrees of the sun
};

// Pixels the renderer left at the background (-1: the float target's clear colour) are masked out:
// a faceted mesh is inscribed in the analytic sphere, so its silhouette is a little inside.
std::vector<uint8_t> coveredMask(const Reference& ref, const std::vector<float>& image) {
    std::vector<uint8_t> m = ref.mask;
    for (size_t p = 0; p < m.size(); ++p)
        if (image[p * 4 + 3] < 0.0f) m[p] = 0;
    return m;
}

// Ray (origin o, direction d, eye space) against a sphere (centre c, radius r): nearest t > 0.
bool hitSphere(glm::dvec3 o, glm::dvec3 d, glm::dvec3 c, double r, double& t) {
    const glm::dvec3 oc = o - c;
    const double b = glm::dot(oc, d), q = glm::dot(oc, oc) - r * r, disc = b * b - q;
    if (disc < 0) return false;
    t = -b - std::sqrt(disc);
    return t > 0;
}

// The mirror sphere (radius 1 at the origin) reflecting the analytic sky, box-filtered over
// ss x ss points a pixel, each clamped to [0, 1] first (the LDR image of the sun).
// edgesOnly: also the background where the ray misses, mask = partly covered pixels only.
Reference mirrorSphereReference(const scene::Scene& s, uint32_t w, uint32_t h, int ss, bool edgesOnly, glm::dvec3 background) {
    const ViewSetup view = cameraView(s, -1, float(w) / float(h));
    const glm::dvec3 centre = glm::dvec3(view.view * glm::dvec4(0, 0, 0, 1));
    const glm::dmat3 eyeToWorld = glm::transpose(glm::dmat3(view.view));
    const glm::dvec3 sun = glm::dvec3(skySunDirection(s));
    Reference ref{w, h, std::vector<double>(size_t(w) * h * 3), std::vector<uint8_t>(size_t(w) * h)};
    ref.nearSun.assign(size_t(w) * h, 0);
    const double sunCone = std::cos(4.0 * M_PI / 180.0);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            glm::dvec3 sum(0);
            int hits = 0;
            bool nearSun = false;
            for (int b = 0; b < ss; ++b)
                for (int a = 0; a < ss; ++a) {
                    const glm::dvec3 d = eyeRay(view, x + (a + 0.5) / ss, y + (b + 0.5) / ss, w, h);
                    double t;
                    if (!hitSphere(glm::dvec3(0), d, centre, 1.0, t)) {
                        sum += background;
                        continue;
                    }
                    const glm::dvec3 n = glm::normalize(t * d - centre);
                    const glm::dvec3 r = d - 2.0 * n * glm::dot(n, d);
                    const glm::dvec3 world = glm::normalize(eyeToWorld * r);
                    sum += glm::clamp(reference::skyColor(world, sun), 0.0, 1.0);
                    nearSun |= glm::dot(world, sun) > sunCone;
                    hits++;
                }
            const size_t p = size_t(y) * w + x;
            const glm::dvec3 c = sum / double(ss * ss);
            for (int k = 0; k < 3; ++k) ref.rgb[p * 3 + size_t(k)] = c[k];
            ref.mask[p] = edgesOnly ? (hits > 0 && hits < ss * ss) : hits == ss * ss;
            ref.nearSun[p] = nearSun;
        }
    return ref;
}

scene::Scene mirrorSphereScene(bool cube, int size, int k, MapFormat format, int slices) {
    scene::Material m;
    m.unlit = true;
    scene::TexgenExtension tg;
    scene::sampleGeneratedMap(tg, cube ? scene::GeneratedMap::CubeMap : scene::GeneratedMap::SphereMap);
    tg.combine = scene::Combine::Replace;
    m.texgen = tg;
    scene::Scene s = singleMeshScene(scene::uvSphere(1.0f, slices, slices / 2), m, {0.8f, 1.0f, 3.2f}, {0, 0, 0}, 0.75f);
    scene::EnvironmentExtension env;
    env.sourceKind = scene::EnvironmentSourceKind::ProceduralSky;
    env.request(cube ? scene::GeneratedMap::CubeMap : scene::GeneratedMap::SphereMap, size);
    env.samples = k;
    env.format = format;
    s.environment = env;
    return s;
}

// Texture shading (Phong table) on a sphere of `slices`, against per-pixel Phong in double on
// the analytic sphere (the same N.L, V.R definitions as docs/scene-format.md).
const glm::vec3 kLightDirection = glm::normalize(glm::vec3(-0.5f, -0.6f, -0.62f)); // the direction light travels

scene::Scene shadingScene(int slices, int tableSize, bool perVertex, MapFormat format) {
    scene::Material m;
    m.unlit = false;
    scene::TextureShadingExtension ts;
    ts.model = scene::ShadingModel::Phong;
    ts.tableSize = tableSize;
    ts.evaluate = perVertex ? scene::Evaluate::Vertex : scene::Evaluate::Fragment;
    m.textureShading = ts;
    scene::Scene s =
        singleMeshScene(scene::uvSphere(1.0f, slices, std::max(4, slices / 2)), m, {0.8f, 1.0f, 3.2f}, {0, 0, 0}, 0.75f);
    scene::Light light;
    light.direction = kLightDirection;
    s.lights.push_back(light);
    scene::EnvironmentExtension env; // only for the table's texel format
    env.format = format;
    s.environment = env;
    return s;
}

Reference phongReference(const scene::Scene& s, uint32_t w, uint32_t h) {
    const ViewSetup view = cameraView(s, -1, float(w) / float(h));
    const glm::dvec3 centre = glm::dvec3(view.view * glm::dvec4(0, 0, 0, 1));
    const glm::dvec3 L = glm::normalize(glm::dmat3(view.view) * -glm::dvec3(kLightDirection));
    const scene::TextureShadingExtension ts = *s.materials[0].textureShading;
    Reference ref{w, h, std::vector<double>(size_t(w) * h * 3), std::vector<uint8_t>(size_t(w) * h)};
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            int corners = 0;
            for (int c = 0; c < 4; ++c) {
                double t;
                corners += hitSphere(glm::dvec3(0), eyeRay(view, x + (c & 1), y + (c >> 1), w, h), centre, 1.0, t);
            }
            const glm::dvec3 d = eyeRay(view, x + 0.5, y + 0.5, w, h);
            double t;
            if (corners < 4 || !hitSphere(glm::dvec3(0), d, centre, 1.0, t)) continue;
            const glm::dvec3 P = t * d, N = glm::normalize(P - centre), V = -d;
            const double NdotL = glm::dot(N, L);
            const double sv = std::clamp(NdotL, 0.0, 1.0);
            const double tv = NdotL > 0 ? std::clamp(glm::dot(V, 2.0 * NdotL * N - L), 0.0, 1.0) : 0.0;
            const glm::dvec3 c = reference::phongTable(sv, tv, glm::dvec3(ts.ambient), glm::dvec3(ts.diffuse),
                                                       glm::dvec3(ts.specular), ts.shininess);
            const size_t p = size_t(y) * w + x;
            for (int k = 0; k < 3; ++k) ref.rgb[p * 3 + size_t(k)] = c[k];
            ref.mask[p] = 1;
        }
    return ref;
}

// Contouring: a ground plane y = 0 with s = z (OBJECT_LINEAR), a stripe texture N x 1 (black
// where fract(s) < 1/4), against the exact box-filtered stripe: 8 x 8 rays a pixel, each
// intersected with the plane.
constexpr double kStripeWidth = 0.25;
constexpr glm::vec3 kPlaneOrigin{-20, 0, 4}, kPlaneU{40, 0, 0}, kPlaneV{0, 0, -60};

scene::Scene contourStripesScene(int size, bool mips) {
    scene::Material m;
    m.unlit = true;
    scene::TexgenExtension tg;
    tg.coords[0].mode = TexgenMode::ObjectLinear;
    tg.coords[0].plane = {0, 0, 1, 0};
    tg.source.kind = scene::TextureSourceKind::Texture2D;
    tg.source.texture = 0;
    tg.combine = scene::Combine::Replace;
    m.texgen = tg;
    scene::Scene s = singleMeshScene(scene::gridQuad(kPlaneOrigin, kPlaneU, kPlaneV, 8), m, {0, 1.2f, 3}, {0, 0, -4}, 0.8f);
    scene::Image img;
    img.width = uint32_t(size);
    img.height = 1;
    for (int i = 0; i < size; ++i) {
        const uint8_t v = (i + 0.5) / size < kStripeWidth ? 0 : 255;
        img.rgba8.insert(img.rgba8.end(), {v, v, v, 255});
    }
    s.images.push_back(img);
    s.samplers.push_back({9729, mips ? 9987 : 9729, 10497, 10497}); // LINEAR / LINEAR_MIPMAP_LINEAR or LINEAR
    s.textures.push_back({0, 0});
    return s;
}

Reference contourStripesReference(const scene::Scene& s, uint32_t w, uint32_t h, int ss) {
    const ViewSetup view = cameraView(s, -1, float(w) / float(h));
    const glm::dmat4 eyeToWorld = glm::inverse(view.view);
    const glm::dvec3 origin = glm::dvec3(eyeToWorld * glm::dvec4(0, 0, 0, 1));
    Reference ref{w, h, std::vector<double>(size_t(w) * h * 3), std::vector<uint8_t>(size_t(w) * h)};
    const glm::dvec3 o(kPlaneOrigin), U(kPlaneU), V(kPlaneV);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            double sum = 0;
            int hits = 0;
            for (int b = 0; b < ss; ++b)
                for (int a = 0; a < ss; ++a) {
                    const glm::dvec3 d = glm::dmat3(eyeToWorld) * eyeRay(view, x + (a + 0.5) / ss, y + (b + 0.5) / ss, w, h);
                    if (d.y >= -1e-12) continue;
                    const glm::dvec3 p = origin + d * (-origin.y / d.y);
                    const double u = glm::dot(p - o, U) / glm::dot(U, U), v = glm::dot(p - o, V) / glm::dot(V, V);
                    if (u < 0 || u > 1 || v < 0 || v > 1) continue;
                    const double st = p.z;
                    sum += st - std::floor(st) < kStripeWidth ? 0.0 : 1.0;
                    hits++;
                }
            const size_t p = size_t(y) * w + x;
            for (int k = 0; k < 3; ++k) ref.rgb[p * 3 + size_t(k)] = sum / std::max(hits, 1);
            ref.mask[p] = hits == ss * ss;
        }
    return ref;
}

// Bump mapping: a 2 x 2 quad at z = 0 (uv (0,0) at (-1,-1), u along +x, v along +y) with
// height h(u,v) = 1/2 + 1/2 sin(2 pi f u) sin(2 pi f v), against Blinn's normal from the exact
// derivatives of h (shaders/bump.glsl's formula with analytic B_u, B_v), output as N/2 + 1/2.
constexpr double kBumpFrequency = 3, kBumpScale = 0.1;

double bumpHeight(double u, double v) {
    return 0.5 + 0.5 * std::sin(2 * M_PI * kBumpFrequency * u) * std::sin(2 * M_PI * kBumpFrequency * v);
}

scene::Scene bumpScene(int size, bool floatHeights) {
    scene::Material m;
    m.unlit = false;
    scene::BumpExtension bump;
    bump.heightTexture = 0;
    bump.scale = float(kBumpScale);
    m.bump = bump;
    scene::Scene s =
        singleMeshScene(scene::gridQuad({-1, -1, 0}, {2, 0, 0}, {0, 2, 0}, 1), m, {0.3f, 0.2f, 2.6f}, {0, 0, 0}, 0.8f);
    scene::Image img;
    img.width = img.height = uint32_t(size);
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i) {
            const double hv = bumpHeight((i + 0.5) / size, (j + 0.5) / size);
            if (floatHeights) {
                img.rgba32f.insert(img.rgba32f.end(), {float(hv), float(hv), float(hv), 1.0f});
            } else {
                const uint8_t b = uint8_t(std::lround(hv * 255.0));
                img.rgba8.insert(img.rgba8.end(), {b, b, b, 255});
            }
        }
    s.images.push_back(img);
    s.samplers.push_back({9729, 9729, 10497, 10497});
    s.textures.push_back({0, 0});
    return s;
}

Reference bumpReference(const scene::Scene& s, uint32_t w, uint32_t h) {
    const ViewSetup view = cameraView(s, -1, float(w) / float(h));
    const glm::dmat4 eyeToWorld = glm::inverse(view.view);
    const glm::dvec3 origin = glm::dvec3(eyeToWorld * glm::dvec4(0, 0, 0, 1));
    const glm::dmat3 R(view.view);
    const glm::dvec3 N = R * glm::dvec3(0, 0, 1), Su = R * glm::dvec3(2, 0, 0), Sv = R * glm::dvec3(0, 2, 0);
    const glm::dvec3 n = glm::cross(Su, Sv);
    const double area = glm::length(n), orientation = glm::dot(n, N) < 0 ? -1.0 : 1.0;
    Reference ref{w, h, std::vector<double>(size_t(w) * h * 3), std::vector<uint8_t>(size_t(w) * h)};
    auto uvAt = [&](double px, double py, glm::dvec2& uv) {
        const glm::dvec3 d = glm::dmat3(eyeToWorld) * eyeRay(view, px, py, w, h);
        if (d.z >= -1e-12) return false;
        const glm::dvec3 p = origin + d * (-origin.z / d.z);
        uv = {(p.x + 1) / 2, (p.y + 1) / 2};
        return uv.x > 0 && uv.x < 1 && uv.y > 0 && uv.y < 1;
    };
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            glm::dvec2 uv, c;
            bool inside = uvAt(x + 0.5, y + 0.5, uv);
            for (int k = 0; k < 4 && inside; ++k) inside = uvAt(x + (k & 1), y + (k >> 1), c);
            if (!inside) continue;
            const double f = 2 * M_PI * kBumpFrequency;
            const double Bu = kBumpScale * 0.5 * f * std::cos(f * uv.x) * std::sin(f * uv.y);
            const double Bv = kBumpScale * 0.5 * f * std::sin(f * uv.x) * std::cos(f * uv.y);
            const glm::dvec3 np = glm::normalize(area * N + orientation * (Bu * glm::cross(N, Sv) - Bv * glm::cross(N, Su)));
            const size_t p = size_t(y) * w + x;
            for (int k = 0; k < 3; ++k) ref.rgb[p * 3 + size_t(k)] = np[k] * 0.5 + 0.5;
            ref.mask[p] = 1;
        }
    return ref;
}

// OBSCURA_BENCH_DUMP=DIR: each case's frame, reference and 8x difference (compared pixels) as PNGs.
void dumpImages(const std::string& dir, std::string name, const RgbaFloatImage& image, const Reference& ref,
                const std::vector<uint8_t>& mask, ErrorSpace space) {
    for (char& c : name)
        if (c == ' ' || c == '=' || c == '/') c = '_';
    std::filesystem::create_directories(dir);
    Rgba8Image a{ref.width, ref.height, {}}, b = a, d = a;
    auto enc = [&](double v) { return space == ErrorSpace::Display ? srgbEncode(v) : std::clamp(v, 0.0, 1.0); };
    for (size_t p = 0; p < size_t(ref.width) * ref.height; ++p) {
        for (int c = 0; c < 3; ++c) {
            const double x = enc(image.pixels[p * 4 + size_t(c)]), y = enc(ref.rgb[p * 3 + size_t(c)]);
            a.pixels.push_back(uint8_t(std::lround(255 * x)));
            b.pixels.push_back(uint8_t(std::lround(255 * y)));
            d.pixels.push_back(mask[p] ? uint8_t(std::min(255.0, std::abs(x - y) * 8 * 255)) : 0);
        }
        a.pixels.push_back(255), b.pixels.push_back(255), d.pixels.push_back(255);
    }
    writePng(dir + "/" + name + "_frame.png", a);
    writePng(dir + "/" + name + "_reference.png", b);
    writePng(dir + "/" + name + "_diff8x.png", d);
}

// A reference computed on first use (a case filtered out by --only costs nothing).
// ---- the pbr lighting mode's image-based light: spheres of metallic 0 and 1 x roughness under the sky ----
// Four spheres in a row (dielectric and metal, roughness 0.3 and 0.8), lit by the analytic sky
// alone, against the BRDF integrated over the sky in double precision (pbr_reference.h) at
// every `stride`-th pixel; the other pixels are left out of the error.
struct PbrSphere {
    glm::vec3 centre, base;
    float metallic, roughness;
};
const PbrSphere kPbrSpheres[] = {{{-2.25f, 0, 0}, {0.2f, 0.45f, 0.8f}, 0.0f, 0.3f},
                                 {{-0.75f, 0, 0}, {0.2f, 0.45f, 0.8f}, 0.0f, 0.8f},
                                 {{0.75f, 0, 0}, {0.95f, 0.64f, 0.54f}, 1.0f, 0.3f},
                                 {{2.25f, 0, 0}, {0.95f, 0.64f, 0.54f}, 1.0f, 0.8f}};

scene::Scene pbrSpheresScene(const scene::ImageBasedLightSettings& settings) {
    scene::Scene s;
    s.source = "bench pbr spheres";
    for (const PbrSphere& sphere : kPbrSpheres) {
        scene::Material m;
        m.baseColorFactor = glm::vec4(sphere.base, 1);
        m.metallic = sphere.metallic;
        m.roughness = sphere.roughness;
        scene::Primitive p = scene::uvSphere(0.7f, 128, 64);
        p.material = int(s.materials.size());
        s.materials.push_back(m);
        s.meshes.push_back({"sphere", {p}});
        s.instances.push_back({int(s.meshes.size()) - 1, int(s.instances.size()), glm::translate(glm::mat4(1), sphere.centre)});
    }
    s.cameras.push_back(scene::cameraLookingAt({0, 0.3f, 6.0f}, {0, 0, 0}, 0.6f, 0.5f, 30.0f));
    s.boundsMin = glm::vec3(-3, -1, -1);
    s.boundsMax = glm::vec3(3, 1, 1);
    scene::EnvironmentExtension env;
    env.sourceKind = scene::EnvironmentSourceKind::ProceduralSky;
    scene::setImageBasedLight(env, settings);
    s.environment = env;
    return s;
}

// `splitSum`: the split-sum approximation with its integrals exact, the method's own floor.
Reference pbrSpheresReference(const scene::Scene& s, uint32_t w, uint32_t h, int stride, bool splitSum) {
    Reference ref{w, h, std::vector<double>(size_t(w) * h * 3, 0.0), std::vector<uint8_t>(size_t(w) * h, 0), {}};
    const ViewSetup view = cameraView(s, 0, float(w) / float(h));
    const glm::dmat4 eyeToWorld = glm::inverse(view.view);
    const glm::dvec3 eye = glm::dvec3(eyeToWorld[3]);
    const reference::Environment sky = reference::skyEnvironment(glm::dvec3(skySunDirection(s)));
    reference::Quadrature q;
    q.grid = 48;
    for (uint32_t y = uint32_t(stride / 2); y < h; y += uint32_t(stride))
        for (uint32_t x = uint32_t(stride / 2); x < w; x += uint32_t(stride)) {
            const glm::dvec3 d = glm::normalize(glm::dmat3(eyeToWorld) * eyeRay(view, x + 0.5, y + 0.5, w, h));
            for (const PbrSphere& sphere : kPbrSpheres) {
                double t = 0;
                if (!hitSphere(eye, d, glm::dvec3(sphere.centre), 0.7, t)) continue;
                const glm::dvec3 n = glm::normalize(eye + d * t - glm::dvec3(sphere.centre));
                if (glm::dot(n, -d) < 0.2) break; // the silhouette: a pixel mixes facets there
                const reference::PbrSurface surface{glm::dvec3(sphere.base), sphere.metallic, sphere.roughness};
                const glm::dvec3 c = splitSum ? reference::splitSumImageBasedLight(surface, n, -d, sky, q)
                                              : reference::integrateImageBasedLight(surface, n, -d, sky, q);
                const size_t p = size_t(y) * w + x;
                for (int k = 0; k < 3; ++k) ref.rgb[p * 3 + size_t(k)] = c[k];
                ref.mask[p] = 1;
                break;
            }
        }
    return ref;
}

struct LazyReference {
    std::function<Reference()> make;
    std::optional<Reference> value;
    const Reference& get() {
        if (!value) value = make();
        return *value;
    }
};

struct Runner {
    const Config& config;
    VulkanContext& ctx;
    ShaderCompiler& compiler;
    std::vector<CaseResult>& results;
    int index = 0;

    void run(CaseResult r, const std::function<scene::Scene()>& makeScene, PlanOptions plan, RenderOptions render,
             LazyReference& lazy, ErrorSpace space, bool timeMaps) {
        if (!selected(config, r.technique, r.name)) return;
        const scene::Scene s = makeScene();
        const Reference* ref = &lazy.get();
        ++index;
        render.floatTarget = true;
        MeasureOptions mo{timeMaps, config.warmup, config.runs};
        try {
            measure(ctx, compiler, s, plan, render, mo, r, [&](FrameRenderer& renderer) {
                const RgbaFloatImage image = renderer.readFloat();
                const Reference* use = ref;
                const bool edges = r.extra.value("edges_only", false);
                auto mask = edges ? use->mask : coveredMask(*use, image.pixels);
                if (!use->nearSun.empty() && !edges) {
                    // The sun disc (radiance 10, a hard edge) gets its own figures: filtering HDR texels
                    // before the clamp widens it, and the point-sampled frame cannot match its box-filtered edge.
                    const ErrorStats all = compareImages(image.pixels, use->rgb, mask, use->width, use->height, space);
                    r.extra["with_sun"] = {
                        {"rmse", all.rmse}, {"max", all.maxError}, {"over_1_255", all.over1}, {"over_3_255", all.over3}};
                    for (size_t p = 0; p < mask.size(); ++p)
                        if (use->nearSun[p]) mask[p] = 0;
                }
                r.error = compareImages(image.pixels, use->rgb, mask, use->width, use->height, space);
                if (const char* dir = std::getenv("OBSCURA_BENCH_DUMP")) dumpImages(dir, r.name, image, *use, mask, space);
                r.hasError = true;
                r.errorSpace = space == ErrorSpace::Display ? "display (sRGB-encoded, clamped)" : "raw";
            });
        } catch (const std::exception& e) {
            progress("  [" + r.technique + "] " + r.name + ": FAILED: " + e.what());
            r.extra["failed"] = e.what();
            results.push_back(r);
            return;
        }
        char line[320];
        std::snprintf(line, sizeof line,
                      "[accuracy %3d] %-18s %-34s rmse %.5f max %.4f >3/255 %5.2f%%  frame %.2f ms (dev %.2f) map %.2f ms", index,
                      r.technique.c_str(), r.name.c_str(), r.error.rmse, r.error.maxError, 100 * r.error.over3,
                      r.frame.wallMs.median, r.frame.deviceMs.median, r.oneOff.mapBuildMs.median);
        progress(line);
        results.push_back(r);
    }
};

} // namespace

// What the pbr mode's image-based light costs and buys: each knob of
// OBSCURA_environment.imageBasedLight varied from the defaults, against the numerical truth; the
// split sum with exact integrals (no maps) is the method's floor; and the frame of pbr against
// fragment and gl on the same scene.
void imageBasedLightCases(Runner& run, const Config& config, uint32_t W) {
    const uint32_t H = W / 2;
    RenderOptions render;
    render.width = W;
    render.height = H;
    render.background = glm::vec4(-1.0f);
    PlanOptions pbr;
    pbr.lighting = LightingMode::Pbr;
    const int stride = config.quick ? 8 : 4;
    LazyReference truth{[&] { return pbrSpheresReference(pbrSpheresScene({}), W, H, stride, false); }};
    auto one = [&](const std::string& knob, const scene::ImageBasedLightSettings& settings, PlanOptions plan) {
        CaseResult r;
        r.technique = "image_based_light";
        r.name = knob + ": spec " + std::to_string(settings.specularSize) + " irr " + std::to_string(settings.irradianceSize) +
                 " brdf " + std::to_string(settings.brdfTableSize) + " samples " + std::to_string(settings.samples) + " " +
                 toString(*plan.lighting);
        r.settings = {{"knob", knob},
                      {"lighting", toString(*plan.lighting)},
                      {"source_size", settings.sourceSize},
                      {"specular_size", settings.specularSize},
                      {"irradiance_size", settings.irradianceSize},
                      {"brdf_table_size", settings.brdfTableSize},
                      {"samples", settings.samples},
                      {"brdf_samples", settings.brdfSamples}};
        run.run(
            r, [&] { return pbrSpheresScene(settings); }, plan, render, truth, ErrorSpace::Raw, true);
    };
    const scene::ImageBasedLightSettings defaults;
    one("defaults", defaults, pbr);
    for (int size : config.quick ? std::vector<int>{32, 512} : std::vector<int>{16, 32, 64, 256, 512}) {
        scene::ImageBasedLightSettings s = defaults;
        s.specularSize = s.sourceSize = size;
        one("specular size", s, pbr);
    }
    for (int samples : config.quick ? std::vector<int>{8, 256} : std::vector<int>{4, 8, 16, 32, 128, 256}) {
        scene::ImageBasedLightSettings s = defaults;
        s.samples = samples;
        one("samples", s, pbr);
    }
    for (int size : config.quick ? std::vector<int>{16} : std::vector<int>{8, 16, 128}) {
        scene::ImageBasedLightSettings s = defaults;
        s.brdfTableSize = size;
        one("brdf table", s, pbr);
    }
    // The same spheres in the two OpenGL-equation modes: their frame time beside pbr's (their
    // error against the pbr truth only says they are other models).
    for (LightingMode mode : {LightingMode::Fragment, LightingMode::Gl}) {
        PlanOptions other;
        other.lighting = mode;
        one("mode", defaults, other);
    }
    // The floor: the split sum with exact integrals, no maps, no renderer.
    if (selected(config, "image_based_light", "split sum exact")) {
        const Reference split = pbrSpheresReference(pbrSpheresScene({}), W, H, stride, true);
        const Reference& t = truth.get();
        std::vector<float> image(size_t(W) * H * 4, -1.0f);
        for (size_t p = 0; p < t.mask.size(); ++p)
            for (int k = 0; k < 3; ++k) image[p * 4 + size_t(k)] = float(split.rgb[p * 3 + size_t(k)]);
        CaseResult r;
        r.technique = "image_based_light";
        r.name = "split sum exact (no maps)";
        r.settings = {{"knob", "method"}, {"lighting", "pbr"}};
        r.error = compareImages(image, t.rgb, t.mask, W, H, ErrorSpace::Raw);
        r.hasError = true;
        r.errorSpace = "raw";
        progress("[accuracy] image_based_light  split sum exact (no maps): rmse " + std::to_string(r.error.rmse));
        run.results.push_back(r);
    }
}

void runAccuracySuite(const Config& config, VulkanContext& ctx, ShaderCompiler& compiler, std::vector<CaseResult>& results) {
    Runner run{config, ctx, compiler, results};
    const uint32_t W = config.quick ? 256 : 512;
    RenderOptions render;
    render.width = render.height = W;
    render.background = glm::vec4(-1.0f);
    PlanOptions plan;

    // ---- environment maps: sphere map vs cube map, size, supersamples, texel format ----
    {
        const int slices = 256;
        LazyReference ref{[&] {
            return mirrorSphereReference(mirrorSphereScene(false, 64, 1, MapFormat::RGBA16F, slices), W, W, 4, false, {});
        }};
        const std::vector<int> sizes =
            config.quick ? std::vector<int>{32, 128, 512, 2048} : std::vector<int>{32, 64, 128, 256, 512, 1024, 2048};
        const std::vector<int> ks = config.quick ? std::vector<int>{1, 4} : std::vector<int>{1, 2, 4, 8};
        for (bool cube : {false, true}) {
            const std::string map = cube ? "cube map" : "sphere map";
            auto one = [&](int size, int k, MapFormat f, const std::string& knob, int meshSlices = 256) {
                CaseResult r;
                r.technique = "environment";
                r.name = map + " " + std::to_string(size) + " k=" + std::to_string(k) + " " + formatName(f) +
                         (meshSlices != slices ? " sphere " + std::to_string(meshSlices) : "");
                r.settings = {{"map", map},
                              {"size", size},
                              {"samples_k", k},
                              {"supersamples", k * k},
                              {"format", formatName(f)},
                              {"knob", knob},
                              {"sphere_slices", meshSlices}};
                run.run(
                    r, [&] { return mirrorSphereScene(cube, size, k, f, meshSlices); }, plan, render, ref, ErrorSpace::Display,
                    true);
            };
            for (int size : sizes) one(size, 1, MapFormat::RGBA16F, "size");
            for (int k : ks)
                if (k != 1) one(256, k, MapFormat::RGBA16F, "samples");
            for (MapFormat f : {MapFormat::RGBA8, MapFormat::RGBA32F}) one(256, 1, f, "format");
            // Texgen is per vertex (GL): the reflection vector is interpolated across each triangle,
            // which no map size can fix; a denser mesh can.
            for (int meshSlices : {64, 1024}) one(512, 1, MapFormat::RGBA16F, "mesh density", meshSlices);
        }
        // The pbr mode's mirror, a white metal of roughness 0: per pixel, the specular cube's level 0
        // (the image-based light's source cube, 128 a face, 4 x 4 supersamples a texel) times F0 A + B.
        CaseResult r;
        r.technique = "environment";
        r.name = "pbr mirror (source cube 128, k=4)";
        r.settings = {{"map", "pbr specular cube"}, {"size", 128}, {"samples_k", 4}, {"knob", "method"}};
        PlanOptions pbr = plan;
        pbr.lighting = LightingMode::Pbr;
        run.run(
            r,
            [&] {
                scene::Scene s = mirrorSphereScene(true, 128, 1, MapFormat::RGBA16F, slices);
                scene::Material& m = s.materials[0];
                m.texgen.reset();
                m.unlit = false;
                m.metallic = 1.0f;
                m.roughness = 0.0f;
                m.baseColorFactor = glm::vec4(1.0f);
                s.environment->map(scene::GeneratedMap::CubeMap).requested = false;
                return s;
            },
            pbr, render, ref, ErrorSpace::Display, true);
    }

    // ---- texture shading: per vertex vs per pixel on several densities, table size and format ----
    {
        LazyReference ref{[&] { return phongReference(shadingScene(32, 256, true, MapFormat::RGBA16F), W, W); }};
        const std::vector<int> densities =
            config.quick ? std::vector<int>{16, 64, 256} : std::vector<int>{8, 16, 32, 64, 128, 256, 512};
        for (bool perVertex : {true, false})
            for (int slices : densities) {
                CaseResult r;
                r.technique = "texture_shading";
                r.name = std::string(perVertex ? "per vertex" : "per pixel") + " sphere " + std::to_string(slices) + " table 256";
                const auto s = shadingScene(slices, 256, perVertex, MapFormat::RGBA16F);
                r.settings = {{"evaluate", perVertex ? "vertex" : "fragment"},
                              {"sphere_slices", slices},
                              {"triangles", s.meshes[0].primitives[0].indices.size() / 3},
                              {"lut_size", 256},
                              {"format", "rgba16f"},
                              {"knob", "density"}};
                run.run(
                    r, [&] { return s; }, plan, render, ref, ErrorSpace::Display, true);
            }
        const std::vector<int> tableSizes =
            config.quick ? std::vector<int>{16, 64, 1024} : std::vector<int>{8, 16, 32, 64, 128, 512, 1024};
        for (int tableSize : tableSizes) {
            CaseResult r;
            r.technique = "texture_shading";
            r.name = "per pixel sphere 256 table " + std::to_string(tableSize);
            r.settings = {{"evaluate", "fragment"},
                          {"sphere_slices", 256},
                          {"lut_size", tableSize},
                          {"format", "rgba16f"},
                          {"knob", "lut_size"}};
            run.run(
                r, [&] { return shadingScene(256, tableSize, false, MapFormat::RGBA16F); }, plan, render, ref,
                ErrorSpace::Display, true);
        }
        for (MapFormat f : {MapFormat::RGBA8, MapFormat::RGBA32F}) {
            CaseResult r;
            r.technique = "texture_shading";
            r.name = std::string("per pixel sphere 256 table 256 ") + formatName(f);
            r.settings = {{"evaluate", "fragment"},
                          {"sphere_slices", 256},
                          {"lut_size", 256},
                          {"format", formatName(f)},
                          {"knob", "format"}};
            run.run(
                r, [&] { return shadingScene(256, 256, false, f); }, plan, render, ref, ErrorSpace::Display, true);
        }
    }

    // ---- contouring stripes: mipmaps or not, stripe texture size, vs analytic box-filtered stripes ----
    {
        LazyReference ref{[&] { return contourStripesReference(contourStripesScene(16, true), W, W, 8); }};
        const std::vector<int> sizes = config.quick ? std::vector<int>{16, 256} : std::vector<int>{4, 16, 64, 256, 1024};
        for (bool mips : {false, true})
            for (int size : sizes) {
                CaseResult r;
                r.technique = "stripes";
                r.name = std::string(mips ? "trilinear mips" : "no mips") + " stripe texture " + std::to_string(size);
                r.settings = {{"mipmaps", mips}, {"size", size}, {"knob", "mipmaps/size"}};
                run.run(
                    r, [&] { return contourStripesScene(size, mips); }, plan, render, ref, ErrorSpace::Display, false);
            }
    }

    // ---- bump mapping: forward vs central differences, height-map size and format, vs analytic ----
    {
        LazyReference ref{[&] { return bumpReference(bumpScene(16, false), W, W); }};
        PlanOptions bumpPlan;
        bumpPlan.debug = DebugOutput::EyeNormal;
        const std::vector<int> sizes =
            config.quick ? std::vector<int>{32, 128, 512} : std::vector<int>{32, 64, 128, 256, 512, 1024};
        for (int differences : {1, 2})
            for (bool floatHeights : {false, true})
                for (int size : sizes) {
                    if (config.quick && floatHeights && differences == 1) continue;
                    CaseResult r;
                    r.technique = "bump";
                    r.name = std::string(differences == 1 ? "forward" : "central") + " " + std::to_string(size) +
                             (floatHeights ? " float heights" : " 8-bit heights");
                    r.settings = {{"differences", differences == 1 ? "forward" : "central"},
                                  {"height_size", size},
                                  {"height_format", floatHeights ? "rgba32f" : "rgba8"},
                                  {"knob", "differences/size"}};
                    bumpPlan.bumpDifferences = differences;
                    run.run(
                        r, [&] { return bumpScene(size, floatHeights); }, bumpPlan, render, ref, ErrorSpace::Raw, false);
                }
    }

    imageBasedLightCases(run, config, W);

    // ---- image resolution and MSAA: silhouette pixels of the mirror sphere (cube map 512) ----
    {
        const std::vector<uint32_t> sizes =
            config.quick ? std::vector<uint32_t>{256, 512} : std::vector<uint32_t>{256, 512, 1024};
        const std::vector<uint32_t> msaa = {1, 4, 8};
        const glm::dvec3 background(0.05);
        for (uint32_t size : sizes) {
            const scene::Scene s = mirrorSphereScene(true, 512, 2, MapFormat::RGBA16F, 256);
            LazyReference ref{[&] { return mirrorSphereReference(s, size, size, 8, true, background); }};
            for (uint32_t samples : msaa) {
                if (!(ctx.limits().framebufferColorSampleCounts & samples)) continue;
                CaseResult r;
                r.technique = "msaa";
                r.name = std::to_string(size) + "x" + std::to_string(size) + " msaa " + std::to_string(samples);
                r.settings = {{"resolution", size}, {"msaa", samples}, {"knob", "resolution/msaa"}};
                r.extra["edges_only"] = true;
                RenderOptions ro;
                ro.width = ro.height = size;
                ro.background = glm::vec4(glm::vec3(background), 1.0f);
                PlanOptions po;
                po.samples = samples;
                run.run(
                    r, [&] { return s; }, po, ro, ref, ErrorSpace::Display, false);
            }
        }
    }

    // ---- the scene as environment: sphere map and cube map built from the scene's cube
    //      against the per-pixel ray-traced reflection, the truth (it has parallax); objects near
    //      the mirror, then 8x farther at the same angular size ----
    for (float scale : {1.0f, 8.0f}) {
        int material = -1;
        const scene::Scene s =
            raytrace::singleMirrorScene(scene::loadScene(config.sourceDir + "/scenes/scene_env_mirror.gltf"), scale, material);
        auto renderFloat = [&](const scene::Scene& sc) {
            const RenderPlan p = buildRenderPlan(sc, plan);
            RenderOptions ro = render;
            ro.floatTarget = true;
            SceneResources resources(ctx, compiler, sc, p);
            FrameRenderer renderer(resources, ro);
            renderer.renderFrame();
            return renderer.readFloat();
        };
        LazyReference ref{[&] {
            const RgbaFloatImage truth =
                renderFloat(raytrace::withReflectionMethod(s, material, raytrace::ReflectionMethod::RayTraced));
            Reference r{truth.width, truth.height, std::vector<double>(size_t(truth.width) * truth.height * 3), {}};
            for (size_t p = 0; p < size_t(truth.width) * truth.height; ++p)
                for (int c = 0; c < 3; ++c) r.rgb[p * 3 + c] = truth.pixels[p * 4 + c];
            r.mask = raytrace::reflectionMask(renderFloat(raytrace::withFlatMaterial(s, material, glm::vec3(0))),
                                              renderFloat(raytrace::withFlatMaterial(s, material, glm::vec3(1))));
            return r;
        }};
        const std::string where = scale == 1.0f ? "near" : "far";
        for (auto method : {raytrace::ReflectionMethod::SphereMap, raytrace::ReflectionMethod::CubeMap,
                            raytrace::ReflectionMethod::RayTraced}) {
            CaseResult r;
            r.technique = "scene environment";
            r.name = std::string(raytrace::toString(method)) + " " + where;
            r.settings = {{"method", raytrace::toString(method)}, {"objects", where}, {"surroundings_scale", scale}};
            run.run(
                r, [&] { return raytrace::withReflectionMethod(s, material, method); }, plan, render, ref, ErrorSpace::Display,
                true);
        }
    }
}

} // namespace obscura::bench
