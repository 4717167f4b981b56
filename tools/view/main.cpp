// obscura-view: an interactive window on the same engine and render plan as obscura-render.
//   obscura-view SCENE [--width W --height H] [--background environment|R,G,B,A] [--device NAME] [--camera N] [--samples N]
//                [--frames N --screenshot OUT.png] [--script FILE] [--color srgb|legacy] [--lighting pbr|fragment|gl]
//                [--save FILE.gltf|FILE.glb] [--present-path auto|swapchain|shm] [--present fifo|mailbox|immediate] [--no-overlay] [--print-fps] [--spin DEG] [--render-scale S]
//                [--validation]
// Exit codes: 0 success, 1 bad input, 2 usage, 3 device, window or Vulkan failure (any
// validation message included).
#include <cstdio>
#include <cstdlib>
#include <string>

#include <CLI/CLI.hpp>

#include "render/render_plan.h"
#include "scene/gltf_loader.h"
#include "script.h"
#include "util/error.h"
#include "util/heap_reuse.h"
#include "util/version.h"
#include "vk/context.h"
#include "viewer.h"

namespace {

bool envFlag(const char* name) {
    const char* v = std::getenv(name);
    return v && *v && std::string(v) != "0";
}

// What the command line gives: the viewer's options and the texts turned into them after parsing.
struct CommandLine {
    obscura::view::ViewerOptions options;
    std::string color = "srgb", present = "fifo", presentPath = "auto", lighting, toneMap = "none", background;
    uint32_t width = 0, height = 0;
    bool noOverlay = false;
};

void addOptions(CLI::App& app, CommandLine& c) {
    using namespace obscura;
    view::ViewerOptions& options = c.options;
    app.set_version_flag(
        "--version", [] { return versionText("obscura-view", VulkanContext::describeDefaultDevice()); },
        "print the version, the git revision and the Vulkan device and driver it would use, and exit");
    app.add_option("scene", options.scene, "glTF scene (.gltf or .glb)")->required();
    app.add_option("--width", c.width, "window width (default 1280)")->check(CLI::Range(1u, 16384u));
    app.add_option("--height", c.height, "window height (default: from the width and the camera's aspectRatio, else 720)")
        ->check(CLI::Range(1u, 16384u));
    app.add_option("--background", c.background,
                   "what shows where no geometry is drawn: environment, or linear R,G,B,A (overrides the scene)");
    app.add_option("--device", options.device,
                   "Vulkan device name substring (also OBSCURA_DEVICE); without one a GPU if the machine has one, else lavapipe "
                   "(its driver alone)");
    app.add_option("--camera", options.camera, "the scene camera to start from (in node order)")->check(CLI::NonNegativeNumber);
    app.add_option("--samples", options.samples, "MSAA samples (1, 2, 4, 8)")->check(CLI::IsMember({1u, 2u, 4u, 8u}));
    app.add_option("--frames", options.frames, "render N frames (after the script), then exit")->check(CLI::PositiveNumber);
    app.add_option("--screenshot", options.screenshot, "with --frames or --script: write the last frame as PNG");
    app.add_option("--script", options.script, "commands to run (camera path, keys, resizes); see docs/viewer.md");
    app.add_option("--color", c.color, "colour handling: srgb (glTF) or legacy (no sRGB anywhere, as OpenGL 2.1)")
        ->check(CLI::IsMember({"srgb", "legacy"}));
    app.add_option("--lighting", c.lighting,
                   "lighting of plain glTF materials: pbr (glTF's BRDF), fragment (per pixel) or gl (OpenGL 2.1, per vertex); "
                   "default: pbr for a scene without OBSCURA_* extensions, else fragment; O steps through them")
        ->check(CLI::IsMember({"pbr", "fragment", "gl"}));
    app.add_option("--tone-map", c.toneMap, "none or khr-pbr-neutral (the Khronos PBR Neutral tone mapper)")
        ->check(CLI::IsMember({"none", "khr-pbr-neutral"}));
    app.add_option("--present-path", c.presentPath,
                   "how frames reach the window: auto (default: MIT-SHM for a software device on an X server with MIT-SHM, "
                   "else a swapchain), swapchain or shm")
        ->check(CLI::IsMember({"auto", "swapchain", "shm"}));
    app.add_option("--present", c.present, "swapchain present mode: fifo (default), mailbox or immediate")
        ->check(CLI::IsMember({"fifo", "mailbox", "immediate"}));
    app.add_option("--save", options.savePresetsTo,
                   "where F9 writes the scene with the presets applied (F1-F8); default obscura-view-STEM.gltf or .glb here");
    app.add_flag("--no-overlay", c.noOverlay, "start with the overlay hidden (H shows it)");
    app.add_flag("--print-fps", options.printFps, "print the measured frame rate at exit");
    app.add_option("--spin", options.spinDegrees, "orbit the camera this many degrees per frame (benchmarks)");
    app.add_option("--render-scale", options.renderScale, "render at this fraction of the window size (S cycles 1, 0.75, 0.5)")
        ->check(CLI::Range(0.1, 1.0));
    app.add_flag("--validation", options.validation, "enable VK_LAYER_KHRONOS_validation (also OBSCURA_VALIDATION=1)");
}

// The options the texts and the environment give (OBSCURA_VALIDATION, OBSCURA_SYNC_VALIDATION, OBSCURA_DEVICE).
void applyOptions(CommandLine& c) {
    using namespace obscura;
    view::ViewerOptions& options = c.options;
    options.color = c.color == "legacy" ? ColorMode::Legacy : ColorMode::Srgb;
    if (!c.lighting.empty()) options.lighting = *lightingModeFromString(c.lighting);
    options.toneMap = *toneMapFromString(c.toneMap);
    options.overlay = !c.noOverlay;
    options.validation = options.validation || envFlag("OBSCURA_VALIDATION");
    options.synchronizationValidation = envFlag("OBSCURA_SYNC_VALIDATION");
    if (options.device.empty() && std::getenv("OBSCURA_DEVICE")) options.device = std::getenv("OBSCURA_DEVICE");
}

// --save names a file of the scene's own container (.gltf or .glb).
void checkSaveName(const obscura::view::ViewerOptions& options) {
    if (options.savePresetsTo.empty()) return;
    auto lower = [](std::string e) {
        for (char& ch : e) ch = char(std::tolower(static_cast<unsigned char>(ch)));
        return e;
    };
    const std::string from = lower(std::filesystem::path(options.scene).extension().string()),
                      to = lower(std::filesystem::path(options.savePresetsTo).extension().string());
    if ((from == ".glb") != (to == ".glb") || (to != ".gltf" && to != ".glb"))
        throw obscura::InputError("--save " + options.savePresetsTo + ": expected a " + (from == ".glb" ? ".glb" : ".gltf") +
                                  " file name, the container of " + options.scene);
}

// Loads and plans the scene (every input error before a window opens), then runs the viewer;
// returns the exit code.
int runViewer(CommandLine& c) {
    using namespace obscura;
    view::ViewerOptions& options = c.options;
    try {
        options.presentMode = view::presentModeFromString(c.present);
        options.presentPath = view::presentPathFromString(c.presentPath);
        // Everything about the input is checked before a window opens.
        scene::Scene scene = scene::loadScene(options.scene);
        checkSaveName(options);
        if (!c.background.empty()) options.background = scene::parseBackgroundOption(c.background, "--background");
        const auto [windowWidth, windowHeight] = view::initialWindowSize(scene, options.camera, c.width, c.height);
        options.width = windowWidth;
        options.height = windowHeight;
        (void)buildRenderPlan(scene, options.planOptions());
        std::vector<view::ScriptCommand> script;
        if (!options.script.empty()) script = view::loadScript(options.script);

        view::ViewerResult result;
        {
            view::Viewer viewer(options, std::move(scene), std::move(script));
            result = viewer.run();
        }
        if (options.validation) std::printf("obscura-view: validation messages: %u\n", result.validationMessages);
        if (result.validationMessages > 0) {
            std::fprintf(stderr, "obscura-view: %u validation message(s)\n", result.validationMessages);
            return 3;
        }
        return 0;
    } catch (const InputError& e) {
        std::fprintf(stderr, "obscura-view: error: %s\n", e.what());
        return 1;
    } catch (const DeviceError& e) {
        std::fprintf(stderr, "obscura-view: device error: %s\n", e.what());
        return 3;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "obscura-view: error: %s\n", e.what());
        return 3;
    }
}

} // namespace

int main(int argc, char** argv) {
    obscura::configureHeapForFewPageFaults();
    CLI::App app{"obscura-view: view a glTF 2.0 scene (with the OBSCURA_* extensions) in a window"};
    CommandLine c;
    addOptions(app, c);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : 2;
    }
    if (!c.options.screenshot.empty() && c.options.frames == 0 && c.options.script.empty()) {
        std::fprintf(stderr, "obscura-view: --screenshot needs --frames N or --script FILE\n");
        return 2;
    }
    applyOptions(c);
    return runViewer(c);
}
