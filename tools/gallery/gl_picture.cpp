// obscura-gl-picture: a scene drawn by Mesa's OpenGL fixed function (OSMesa, tools/gl_reference)
// with the scene's camera, for the README gallery's "GL beside Obscura" pictures.
//   obscura-gl-picture SCENE -o OUT.png [--width W] [--height H] [--color legacy|srgb]
// Maps Obscura builds with compute passes are given to GL as their double-precision CPU twins
// (engine/render/maps/map_reference.h): the contouring stripes, and the sphere map of the
// procedural sky for the scene's camera. Exit codes as obscura-render's: 0 success, 1 bad input
// or a map GL cannot be given (another generated map or source), 2 usage, 3 OSMesa or GL failure.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include <CLI/CLI.hpp>

#include "gl_reference.h"
#include "image/image_io.h"
#include "render/camera.h"
#include "render/maps/map_passes.h"
#include "render/maps/map_reference.h"
#include "render/render_plan.h"
#include "render/renderer.h"
#include "scene/gltf_loader.h"
#include "util/error.h"

namespace {

using namespace obscura;

// The CPU twins of the maps GL can be given; other generated maps stay missing (GL refuses).
std::map<scene::GeneratedMap, gl_reference::MapImages> cpuMaps(const scene::Scene& scene, const RenderPlan& plan,
                                                               const ViewSetup& view) {
    std::map<scene::GeneratedMap, gl_reference::MapImages> maps;
    for (const PlannedMap& m : plan.maps) {
        const int n = int(m.size), k = std::max(1, m.samples);
        scene::Image image;
        image.name = m.name() + " (CPU reference)";
        if (m.kind == scene::GeneratedMap::Stripes) {
            const double width = scene.environment ? scene.environment->stripesWidth : 0.5;
            image.width = m.size;
            image.height = 1;
            for (int i = 0; i < n; ++i) {
                const auto v = uint8_t(std::lround(std::clamp(reference::stripesTexel(i, n, k, width), 0.0, 1.0) * 255.0));
                image.rgba8.insert(image.rgba8.end(), {v, v, v, 255});
            }
            maps[m.kind] = {{image}, scene::Sampler{9729, 9987, 10497, 10497}}; // repeat, trilinear (as Obscura's)
        } else if (m.kind == scene::GeneratedMap::SphereMap &&
                   (!scene.environment || scene.environment->sourceKind == scene::EnvironmentSourceKind::ProceduralSky)) {
            const glm::dmat3 eyeToWorld = glm::transpose(glm::dmat3(view.view));
            const glm::dvec3 sun = skySunDirection(scene);
            image.width = image.height = m.size;
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i) {
                    const glm::dvec3 c = reference::sphereMapTexel(i, j, n, k, eyeToWorld, sun);
                    image.rgba32f.insert(image.rgba32f.end(), {float(c.r), float(c.g), float(c.b), 1.0f});
                }
            maps[m.kind] = {{image}, scene::Sampler{9729, 9987, 33071, 33071}}; // clamp, trilinear
        }
    }
    return maps;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"obscura-gl-picture: draw a glTF scene with Mesa's OpenGL fixed function (OSMesa)"};
    std::string scenePath, output, color = "legacy";
    uint32_t width = 384, height = 384;
    app.add_option("scene", scenePath, "glTF scene")->required();
    app.add_option("-o,--output", output, "output PNG")->required();
    app.add_option("--width", width, "image width")->check(CLI::Range(1u, 16384u));
    app.add_option("--height", height, "image height")->check(CLI::Range(1u, 16384u));
    app.add_option("--color", color, "legacy (GL 2.1: no sRGB) or srgb")->check(CLI::IsMember({"srgb", "legacy"}));
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 2;
    }
    try {
        const obscura::scene::Scene scene = obscura::scene::loadScene(scenePath);
        obscura::gl_reference::Options options;
        options.width = width;
        options.height = height;
        options.color = color == "srgb" ? obscura::ColorMode::Srgb : obscura::ColorMode::Legacy;
        options.view = obscura::cameraView(scene, -1, float(width) / float(height));
        obscura::PlanOptions planOptions;
        planOptions.color = options.color;
        const obscura::RenderPlan plan = obscura::buildRenderPlan(scene, planOptions);
        // The renderer's clear colour (an "environment" background has no GL form: GL shows black there).
        options.clearColor = plan.drawsEnvironmentBackground() ? glm::vec4(0, 0, 0, 1) : plan.background.color;
        options.generatedMaps = cpuMaps(scene, plan, options.view);
        obscura::writePng(output, obscura::gl_reference::renderWithGl(scene, options));
        return 0;
    } catch (const obscura::InputError& e) {
        std::fprintf(stderr, "obscura-gl-picture: error: %s\n", e.what());
        return 1;
    } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "obscura-gl-picture: %s: GL cannot draw this scene: %s\n", scenePath.c_str(), e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "obscura-gl-picture: error: %s\n", e.what());
        return 3;
    }
}
