// obscura-render: renders glTF scenes offscreen to PNG.
//   obscura-render SCENE -o OUT.png [--width W] [--height H] [--camera N] [--samples N]
//                  [--stats OUT.json] [--device NAME] [--color srgb|legacy] [--plan] [--dump-maps DIR]
//                  [--allow-outside DIR] [--memory-budget MB]
// Exit codes: 0 success, 1 bad input, 2 usage, 3 device or Vulkan failure.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "image/image_io.h"
#include "render/maps/map_passes.h"
#include "render/render_plan.h"
#include "render/renderer.h"
#include "render/resource_limits.h"
#include "scene/gltf_loader.h"
#include "util/error.h"
#include "vk/context.h"
#include "vk/shader_compiler.h"

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

struct Arguments {
    std::string scene;
    std::string output;
    uint32_t width = 1024, height = 1024;
    int camera = -1;
    uint32_t samples = 1;
    std::string stats;
    std::string device;
    std::string color = "srgb";
    bool planOnly = false;
    std::string dumpMaps;
    bool validation = false;
    std::vector<std::string> allowOutside;
    std::string floatOutput;
    uint64_t memoryBudgetMb = 4096;
};

bool envFlag(const char* name) {
    const char* v = std::getenv(name);
    return v && *v && std::string(v) != "0";
}

int run(const Arguments& args) {
    using namespace obscura;
    const auto totalStart = Clock::now();
    nlohmann::json stats;

    auto t = Clock::now();
    scene::LoadOptions loadOptions;
    for (const auto& p : args.allowOutside) loadOptions.allowedFolders.emplace_back(p);
    loadOptions.memoryBudget = args.memoryBudgetMb << 20;
    const scene::Scene scene = scene::loadScene(args.scene, loadOptions);
    PlanOptions planOptions;
    planOptions.color = args.color == "legacy" ? ColorMode::Legacy : ColorMode::Srgb;
    planOptions.samples = args.samples;
    const RenderPlan plan = buildRenderPlan(scene, planOptions);
    const double loadMs = msSince(t);
    if (args.planOnly) {
        std::cout << plan.describe();
        return 0;
    }
    // Refused before anything is allocated on the device.
    checkMemoryBudget(estimateResources(scene, plan, args.width, args.height, args.samples, !args.floatOutput.empty()),
                      args.memoryBudgetMb << 20, args.scene);

    ContextOptions contextOptions;
    contextOptions.validation = args.validation || envFlag("OBSCURA_VALIDATION");
    contextOptions.synchronizationValidation = envFlag("OBSCURA_SYNC_VALIDATION");
    contextOptions.deviceFilter = !args.device.empty() ? args.device : (std::getenv("OBSCURA_DEVICE") ? std::getenv("OBSCURA_DEVICE") : "");
    t = Clock::now();
    VulkanContext ctx(contextOptions);
    checkDeviceLimits(ctx.limits(), scene, plan, args.width, args.height);
    const double initMs = msSince(t);
    ShaderCompiler compiler;

    RenderOptions renderOptions;
    renderOptions.width = args.width;
    renderOptions.height = args.height;
    renderOptions.camera = args.camera;
    renderOptions.floatTarget = !args.floatOutput.empty();
    t = Clock::now();
    Renderer renderer(ctx, compiler, scene, plan, renderOptions);
    const double setupMs = msSince(t);

    t = Clock::now();
    renderer.renderFrame();
    const double renderMs = msSince(t);

    t = Clock::now();
    if (renderOptions.floatTarget) {
        RgbaFloatImage image = renderer.readFloat();
        size_t nonFinite = 0;
        for (float v : image.pixels) nonFinite += !std::isfinite(v);
        stats["non_finite_values"] = nonFinite;
        writeHdr(args.floatOutput, image);
        if (nonFinite) std::fprintf(stderr, "obscura-render: %zu NaN or Inf values in the float target\n", nonFinite);
    }
    const double readbackStart = msSince(t);
    (void)readbackStart;
    if (!args.output.empty() && !renderOptions.floatTarget) writePng(args.output, renderer.readRgba8());
    const double readbackMs = msSince(t);
    if (!args.dumpMaps.empty() && renderer.maps()) renderer.maps()->dump(args.dumpMaps, planOptions.color);

    const uint32_t validationMessages = ctx.validationMessageCount();
    if (!args.stats.empty()) {
        stats["device"] = ctx.deviceName();
        stats["scene"] = args.scene;
        stats["width"] = args.width;
        stats["height"] = args.height;
        stats["samples"] = renderer.target().samples;
        stats["passes"] = nlohmann::json::array();
        for (const auto& p : renderer.lastPasses()) stats["passes"].push_back({{"name", p.name}, {"kind", p.kind}, {"ms", p.ms}});
        stats["pipelines"] = nlohmann::json::array();
        for (const auto& p : plan.pipelines) {
            nlohmann::json defines = nlohmann::json::array();
            for (const auto& d : p.defines) defines.push_back(d.value == "1" ? d.name : d.name + "=" + d.value);
            stats["pipelines"].push_back({{"name", p.name}, {"defines", defines}});
        }
        stats["maps"] = renderer.mapsJson();
        stats["shaders"] = {{"compiled", compiler.stats().compiled}, {"cached", compiler.stats().cached}};
        stats["plan"] = plan.toJson();
        stats["memory"] = renderer.memoryJson();
        stats["counters"] = {{"pipelines_created", renderer.counters().pipelinesCreated},
                             {"descriptor_sets_allocated", renderer.counters().descriptorSetsAllocated},
                             {"frames", renderer.counters().frames}};
        stats["validation"] = {{"enabled", ctx.validationEnabled()}, {"messages", validationMessages}};
        stats["timings_ms"] = {{"load", loadMs},
                               {"init", initMs},
                               {"compile", compiler.stats().compileMs + renderer.pipelineCreateMs()},
                               {"upload", renderer.uploadMs()},
                               {"setup", setupMs},
                               {"render", renderMs},
                               {"readback", readbackMs},
                               {"total", msSince(totalStart)}};
        std::ofstream out(args.stats);
        if (!out) throw std::runtime_error("cannot write " + args.stats);
        out << stats.dump(2) << "\n";
    }
    if (validationMessages > 0) {
        std::fprintf(stderr, "obscura-render: %u validation message(s)\n", validationMessages);
        return 3;
    }
    if (stats.contains("non_finite_values") && stats["non_finite_values"].get<size_t>() > 0) return 3;
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"obscura-render: render a glTF 2.0 scene (with the OBSCURA_* extensions) offscreen to PNG"};
    Arguments args;
    app.add_option("scene", args.scene, "glTF scene (.gltf or .glb)")->required();
    app.add_option("-o,--output", args.output, "output PNG");
    app.add_option("--width", args.width, "image width")->check(CLI::Range(1u, 65536u));
    app.add_option("--height", args.height, "image height")->check(CLI::Range(1u, 65536u));
    app.add_option("--camera", args.camera, "camera index (in node order)")->check(CLI::NonNegativeNumber);
    app.add_option("--samples", args.samples, "MSAA samples (1, 2, 4, 8)")->check(CLI::IsMember({1u, 2u, 4u, 8u, 16u}));
    app.add_option("--stats", args.stats, "write statistics JSON");
    app.add_option("--device", args.device, "Vulkan device name substring (also OBSCURA_DEVICE)");
    app.add_option("--color", args.color, "colour handling: srgb (glTF) or legacy (no sRGB anywhere, as OpenGL 2.1)")
        ->check(CLI::IsMember({"srgb", "legacy"}));
    app.add_flag("--plan", args.planOnly, "print the render plan and exit without rendering");
    app.add_option("--dump-maps", args.dumpMaps, "write every generated map into this folder");
    app.add_flag("--validation", args.validation, "enable VK_LAYER_KHRONOS_validation (also OBSCURA_VALIDATION=1)");
    app.add_option("--allow-outside", args.allowOutside, "folder outside the scene's own from which URIs may be read");
    app.add_option("--memory-budget", args.memoryBudgetMb,
                   "MiB the scene and the render may take (decoded geometry and images, device images); default 4096")
        ->check(CLI::Range(uint64_t(1), uint64_t(1) << 20));
    app.add_option("--float-output", args.floatOutput, "render to an RGBA32F target, write it as .hdr and fail on NaN/Inf");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : 2;
    }
    if (args.output.empty() && !args.planOnly && args.floatOutput.empty()) {
        std::fprintf(stderr, "obscura-render: -o OUT.png is required (or --plan)\n");
        return 2;
    }
    try {
        return run(args);
    } catch (const obscura::InputError& e) {
        std::fprintf(stderr, "obscura-render: error: %s\n", e.what());
        return 1;
    } catch (const obscura::DeviceError& e) {
        std::fprintf(stderr, "obscura-render: device error: %s\n", e.what());
        return 3;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "obscura-render: error: %s\n", e.what());
        return 3;
    }
}
