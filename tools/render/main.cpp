// obscura-render: renders glTF scenes offscreen to PNG.
//   obscura-render SCENE -o OUT.png [SCENE -o OUT.png ...] [--list FILE] [--width W] [--height H]
//                  [--camera N] [--samples N] [--frames N] [--stats OUT.json] [--device NAME]
//                  [--color srgb|legacy] [--lighting fragment|gl] [--plan] [--dump-maps DIR] [--allow-outside DIR] [--memory-budget MB]
// Several scenes render in one process (batch mode), sharing the device and the compiled shaders.
// Exit codes: 0 success, 1 bad input, 2 usage, 3 device or Vulkan failure.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <sys/resource.h>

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

struct Job {
    std::string scene;
    std::string output;
};

struct Arguments {
    std::vector<std::string> scenes;
    std::vector<std::string> outputs;
    std::string list;
    uint32_t width = 1024, height = 1024;
    int camera = -1;
    uint32_t samples = 1;
    uint32_t frames = 1;
    std::string stats;
    std::string device;
    std::string color = "srgb";
    std::string lighting = "fragment";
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

// The jobs: SCENE/-o pairs in order, then the lines "SCENE OUT" of --list (relative to its folder).
std::vector<Job> collectJobs(const Arguments& args) {
    std::vector<Job> jobs;
    for (size_t i = 0; i < args.scenes.size(); ++i)
        jobs.push_back({args.scenes[i], i < args.outputs.size() ? args.outputs[i] : std::string()});
    if (!args.list.empty()) {
        std::ifstream in(args.list);
        if (!in) throw obscura::InputError(args.list + ": cannot read the list file");
        std::string line;
        int number = 0;
        while (std::getline(in, line)) {
            ++number;
            if (line.empty() || line[0] == '#') continue;
            std::istringstream fields(line);
            Job job;
            std::string extra;
            if (!(fields >> job.scene >> job.output) || (fields >> extra))
                throw obscura::InputError(args.list + ":" + std::to_string(number) + ": expected \"SCENE OUTPUT.png\"");
            jobs.push_back(job);
        }
    }
    return jobs;
}

nlohmann::json pipelinesJson(const obscura::RenderPlan& plan) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& p : plan.pipelines) {
        nlohmann::json defines = nlohmann::json::array();
        for (const auto& d : p.defines) defines.push_back(d.value == "1" ? d.name : d.name + "=" + d.value);
        out.push_back({{"name", p.name}, {"defines", defines}});
    }
    return out;
}

// Loads, plans and renders one scene; returns its statistics. `failed` is set for NaN/Inf output.
nlohmann::json renderJob(obscura::VulkanContext& ctx, obscura::ShaderCompiler& compiler, const Arguments& args,
                         const Job& job, bool& failed) {
    using namespace obscura;
    const auto jobStart = Clock::now();
    const ShaderCompilerStats shadersBefore = compiler.stats();
    nlohmann::json stats;

    auto t = Clock::now();
    scene::LoadOptions loadOptions;
    for (const auto& p : args.allowOutside) loadOptions.allowedFolders.emplace_back(p);
    loadOptions.memoryBudget = args.memoryBudgetMb << 20;
    const scene::Scene scene = scene::loadScene(job.scene, loadOptions);
    PlanOptions planOptions;
    planOptions.color = args.color == "legacy" ? ColorMode::Legacy : ColorMode::Srgb;
    planOptions.lighting = *lightingModeFromString(args.lighting);
    planOptions.samples = args.samples;
    const RenderPlan plan = buildRenderPlan(scene, planOptions);
    const double loadMs = msSince(t);
    // Refused before anything is allocated on the device.
    checkMemoryBudget(estimateResources(scene, plan, args.width, args.height, args.samples, !args.floatOutput.empty()),
                      args.memoryBudgetMb << 20, job.scene);
    checkDeviceLimits(ctx.limits(), scene, plan, args.width, args.height);

    RenderOptions renderOptions;
    renderOptions.width = args.width;
    renderOptions.height = args.height;
    renderOptions.camera = args.camera;
    renderOptions.floatTarget = !args.floatOutput.empty();
    t = Clock::now();
    Renderer renderer(ctx, compiler, scene, plan, renderOptions);
    const double setupMs = msSince(t);

    // The first frame includes lavapipe's JIT of every pipeline and the map builds; later
    // frames are the steady state, which must allocate and create nothing.
    t = Clock::now();
    renderer.renderFrame();
    const double firstFrameMs = msSince(t);
    std::vector<double> frameMs;
    for (uint32_t f = 1; f < args.frames; ++f) {
        const auto ft = Clock::now();
        renderer.renderFrame();
        frameMs.push_back(msSince(ft));
    }

    t = Clock::now();
    if (renderOptions.floatTarget) {
        RgbaFloatImage image = renderer.readFloat();
        size_t nonFinite = 0;
        for (float v : image.pixels) nonFinite += !std::isfinite(v);
        stats["non_finite_values"] = nonFinite;
        writeHdr(args.floatOutput, image);
        if (nonFinite) {
            std::fprintf(stderr, "obscura-render: %s: %zu NaN or Inf values in the float target\n", job.scene.c_str(), nonFinite);
            failed = true;
        }
    }
    if (!job.output.empty() && !renderOptions.floatTarget) writePng(job.output, renderer.readRgba8());
    const double readbackMs = msSince(t);
    if (!args.dumpMaps.empty() && renderer.maps()) renderer.maps()->dump(args.dumpMaps, planOptions.color);

    stats["scene"] = job.scene;
    stats["output"] = job.output;
    stats["width"] = args.width;
    stats["height"] = args.height;
    stats["samples"] = renderer.target().samples;
    stats["passes"] = nlohmann::json::array();
    for (const auto& p : renderer.lastPasses()) stats["passes"].push_back({{"name", p.name}, {"kind", p.kind}, {"ms", p.ms}});
    stats["pipelines"] = pipelinesJson(plan);
    stats["maps"] = renderer.mapsJson();
    const ShaderCompilerStats& shaders = compiler.stats();
    stats["shaders"] = {{"compiled", shaders.compiled - shadersBefore.compiled},
                        {"cached", shaders.cached - shadersBefore.cached},
                        {"reused", shaders.reused - shadersBefore.reused}};
    stats["plan"] = plan.toJson();
    stats["memory"] = renderer.memoryJson();
    stats["counters"] = {{"pipelines_created", renderer.counters().pipelinesCreated},
                         {"descriptor_sets_allocated", renderer.counters().descriptorSetsAllocated},
                         {"frames", renderer.counters().frames},
                         {"steady_state_allocations", renderer.counters().steadyStateAllocations}};
    nlohmann::json timings = {{"load", loadMs},
                              {"compile", (shaders.compileMs - shadersBefore.compileMs) + renderer.pipelineCreateMs()},
                              {"upload", renderer.uploadMs()},
                              {"setup", setupMs},
                              {"render", firstFrameMs},
                              {"readback", readbackMs},
                              {"total", msSince(jobStart)}};
    if (!frameMs.empty()) {
        std::sort(frameMs.begin(), frameMs.end());
        timings["steady_frame_median"] = frameMs[frameMs.size() / 2];
        timings["steady_frame_min"] = frameMs.front();
        timings["steady_frame_max"] = frameMs.back();
    }
    stats["timings_ms"] = timings;
    return stats;
}

int run(const Arguments& args) {
    using namespace obscura;
    const auto totalStart = Clock::now();
    const std::vector<Job> jobs = collectJobs(args);
    if (jobs.empty()) throw InputError("no scene given");

    if (args.planOnly) {
        for (const auto& job : jobs) {
            scene::LoadOptions loadOptions;
            for (const auto& p : args.allowOutside) loadOptions.allowedFolders.emplace_back(p);
            loadOptions.memoryBudget = args.memoryBudgetMb << 20;
            PlanOptions planOptions;
            planOptions.color = args.color == "legacy" ? ColorMode::Legacy : ColorMode::Srgb;
            planOptions.lighting = *lightingModeFromString(args.lighting);
            planOptions.samples = args.samples;
            if (jobs.size() > 1) std::cout << job.scene << ":\n";
            std::cout << buildRenderPlan(scene::loadScene(job.scene, loadOptions), planOptions).describe();
        }
        return 0;
    }
    for (const auto& job : jobs)
        if (job.output.empty() && args.floatOutput.empty())
            throw InputError(job.scene + ": no output file for this scene (give -o OUT.png after it)");

    ContextOptions contextOptions;
    contextOptions.validation = args.validation || envFlag("OBSCURA_VALIDATION");
    contextOptions.synchronizationValidation = envFlag("OBSCURA_SYNC_VALIDATION");
    contextOptions.deviceFilter = !args.device.empty() ? args.device : (std::getenv("OBSCURA_DEVICE") ? std::getenv("OBSCURA_DEVICE") : "");
    auto t = Clock::now();
    VulkanContext ctx(contextOptions);
    const double initMs = msSince(t);
    ShaderCompiler compiler;

    bool failed = false;
    std::vector<nlohmann::json> results;
    for (const auto& job : jobs) results.push_back(renderJob(ctx, compiler, args, job, failed));

    const uint32_t validationMessages = ctx.validationMessageCount();
    if (!args.stats.empty()) {
        rusage usage{};
        getrusage(RUSAGE_SELF, &usage);
        auto finish = [&](nlohmann::json& j) {
            j["device"] = ctx.deviceName();
            j["validation"] = {{"enabled", ctx.validationEnabled()}, {"messages", validationMessages}};
            j["peak_rss_bytes"] = int64_t(usage.ru_maxrss) * 1024;
        };
        nlohmann::json stats;
        if (results.size() == 1) {
            stats = results[0];
            stats["timings_ms"]["init"] = initMs;
            stats["timings_ms"]["total"] = msSince(totalStart);
        } else {
            stats["jobs"] = results;
            stats["timings_ms"] = {{"init", initMs}, {"total", msSince(totalStart)}};
        }
        finish(stats);
        std::ofstream out(args.stats);
        if (!out) throw std::runtime_error("cannot write " + args.stats);
        out << stats.dump(2) << "\n";
    }
    if (validationMessages > 0) {
        std::fprintf(stderr, "obscura-render: %u validation message(s)\n", validationMessages);
        return 3;
    }
    return failed ? 3 : 0;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"obscura-render: render glTF 2.0 scenes (with the OBSCURA_* extensions) offscreen to PNG"};
    Arguments args;
    app.add_option("scene", args.scenes, "glTF scenes (.gltf or .glb); each is followed by its -o OUT.png");
    app.add_option("-o,--output", args.outputs, "output PNG of the scene before it (repeat for batch mode)")
        ->allow_extra_args(false);
    app.add_option("--list", args.list, "a file of \"SCENE OUTPUT.png\" lines to render in this process");
    app.add_option("--width", args.width, "image width")->check(CLI::Range(1u, 65536u));
    app.add_option("--height", args.height, "image height")->check(CLI::Range(1u, 65536u));
    app.add_option("--camera", args.camera, "camera index (in node order)")->check(CLI::NonNegativeNumber);
    app.add_option("--samples", args.samples, "MSAA samples (1, 2, 4, 8)")->check(CLI::IsMember({1u, 2u, 4u, 8u, 16u}));
    app.add_option("--frames", args.frames, "render this many frames (the stats give the steady-state frame time)")
        ->check(CLI::Range(1u, 100000u));
    app.add_option("--stats", args.stats, "write statistics JSON");
    app.add_option("--device", args.device, "Vulkan device name substring (also OBSCURA_DEVICE)");
    app.add_option("--color", args.color, "colour handling: srgb (glTF) or legacy (no sRGB anywhere, as OpenGL 2.1)")
        ->check(CLI::IsMember({"srgb", "legacy"}));
    app.add_option("--lighting", args.lighting,
                   "lighting of plain glTF materials: fragment (per pixel) or gl (OpenGL 2.1's fixed function, per vertex)")
        ->check(CLI::IsMember({"fragment", "gl"}));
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
    if (args.scenes.empty() && args.list.empty()) {
        std::fprintf(stderr, "obscura-render: a SCENE (or --list FILE) is required; --help lists the options\n");
        return 2;
    }
    if (!args.planOnly && args.floatOutput.empty() && args.outputs.size() != args.scenes.size()) {
        std::fprintf(stderr, "obscura-render: each SCENE needs its -o OUT.png (%zu scene(s), %zu output(s)); or --plan\n",
                     args.scenes.size(), args.outputs.size());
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
