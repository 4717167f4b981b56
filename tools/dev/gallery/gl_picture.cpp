// obscura-gl-picture: a scene drawn by Mesa's OpenGL fixed function (OSMesa, tools/gl_reference)
// with the scene's camera, for the README gallery's "GL beside Obscura" pictures.
//   obscura-gl-picture SCENE -o OUT.png [--width W] [--height H] [--color legacy|srgb]
// Maps Obscura builds with compute passes are given to GL as their double-precision CPU twins
// (tools/gl_reference/reference_maps.h, the tests' too): the contouring stripes, the Phong map,
// and the sphere and cube maps of the procedural sky for the scene's camera. Exit codes as obscura-render's: 0 success, 1 bad input
// or a map GL cannot be given (another generated map or source), 2 usage, 3 OSMesa or GL failure.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>
#include <stdexcept>

#include <CLI/CLI.hpp>

#include "gl_reference.h"
#include "reference_maps.h"
#include "image/image_io.h"
#include "render/camera.h"
#include "render/render_plan.h"
#include "scene/gltf_loader.h"
#include "util/error.h"
#include "util/version.h"

int main(int argc, char** argv) {
    CLI::App app{"obscura-gl-picture: draw a glTF scene with Mesa's OpenGL fixed function (OSMesa)"};
    app.set_version_flag(
        "--version", [] { return obscura::versionText("obscura-gl-picture", "OpenGL: Mesa's OSMesa (no Vulkan device)\n"); },
        "print the version and the git revision, and exit");
    std::string scenePath, output, color = "legacy";
    uint32_t width = 384, height = 384, frames = 0;
    app.add_option("scene", scenePath, "glTF scene")->required();
    app.add_option("-o,--output", output, "output PNG")->required();
    app.add_option("--width", width, "image width")->check(CLI::Range(1u, 16384u));
    app.add_option("--height", height, "image height")->check(CLI::Range(1u, 16384u));
    app.add_option("--color", color, "legacy (GL 2.1: no sRGB) or srgb")->check(CLI::IsMember({"srgb", "legacy"}));
    app.add_option("--frames", frames, "also draw this many frames and print their median time (for profiling GL's frames)")
        ->check(CLI::Range(1u, 100000u));
    bool standIns = false;
    app.add_flag(
        "--stand-in-maps", standIns,
        "generated maps as grey textures of the same size and format (obscura-bench's GL peer) instead of their CPU twins");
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
        if (standIns)
            options.missingMap = obscura::gl_reference::MissingMap::StandIn;
        else
            options.generatedMaps = obscura::gl_reference::referenceMaps(scene, options.view);
        if (frames > 0) {
            obscura::gl_reference::FixedFunctionGl gl(scene, options);
            std::vector<double> ms;
            for (uint32_t i = 0; i < frames; ++i) {
                const auto start = std::chrono::steady_clock::now();
                gl.draw();
                ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
            }
            std::nth_element(ms.begin(), ms.begin() + ms.size() / 2, ms.end());
            std::printf("GL frame median %.3f ms over %u frames (glClear + draws + glFinish)\n", ms[ms.size() / 2], frames);
        }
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
