#include "render_job.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "render/maps/map_passes.h"
#include "render/frame_renderer.h"
#include "render/resource_limits.h"

namespace obscura::render_tool {

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

nlohmann::json pipelinesJson(const RenderPlan& plan) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& p : plan.pipelines) {
        nlohmann::json defines = nlohmann::json::array();
        for (const auto& d : p.defines) defines.push_back(d.value == "1" ? d.name : d.name + "=" + d.value);
        out.push_back({{"name", p.name}, {"defines", defines}});
    }
    return out;
}

} // namespace

scene::LoadOptions loadOptionsFor(const Arguments& args) {
    scene::LoadOptions loadOptions;
    for (const auto& p : args.allowOutside) loadOptions.allowedFolders.emplace_back(p);
    loadOptions.memoryBudget = args.memoryBudgetMb << 20;
    return loadOptions;
}

PlanOptions planOptionsFor(const SceneSettings& settings) {
    PlanOptions planOptions;
    planOptions.color = settings.color == "legacy" ? ColorMode::Legacy : ColorMode::Srgb;
    if (!settings.lighting.empty()) planOptions.lighting = *lightingModeFromString(settings.lighting);
    planOptions.toneMap = *toneMapFromString(settings.toneMap);
    planOptions.samples = settings.samples;
    if (!settings.background.empty()) planOptions.background = scene::parseBackgroundOption(settings.background, "--background");
    return planOptions;
}

OutputSize outputSizeFor(const SceneSettings& settings, const scene::Scene& scene) {
    auto given = [](uint32_t v) { return v ? std::optional<uint32_t>(v) : std::nullopt; };
    return outputSize(scene, settings.camera, given(settings.width), given(settings.height));
}

RenderedJob renderJob(VulkanContext& ctx, ShaderCompiler& compiler, const Arguments& args, const Job& job,
                      const LoadedScene& loaded) {
    const auto jobStart = Clock::now();
    const ShaderCompilerStats shadersBefore = compiler.stats();
    RenderedJob result;
    nlohmann::json& stats = result.stats;

    auto t = Clock::now();
    const scene::Scene& scene = loaded.scene;
    const PlanOptions planOptions = planOptionsFor(job.settings);
    const RenderPlan plan = buildRenderPlan(scene, planOptions);
    const OutputSize size = outputSizeFor(job.settings, scene);
    const double loadMs = loaded.loadMs + msSince(t); // the read ran on its own thread, beside init or the job before
    // Refused before anything is allocated on the device.
    checkMemoryBudget(estimateResources(scene, plan, size.width, size.height, job.settings.samples, !args.floatOutput.empty()),
                      args.memoryBudgetMb << 20, job.scene);
    checkDeviceLimits(ctx.limits(), scene, plan, size.width, size.height);

    RenderOptions renderOptions;
    renderOptions.width = size.width;
    renderOptions.height = size.height;
    renderOptions.camera = job.settings.camera;
    renderOptions.floatTarget = !args.floatOutput.empty();
    t = Clock::now();
    SceneResources resources(ctx, compiler, scene, plan);
    FrameRenderer renderer(resources, renderOptions);
    const double setupMs = msSince(t);

    // The first frame includes lavapipe's JIT of every pipeline and the map builds; later
    // frames are the steady state, which must allocate and create nothing.
    t = Clock::now();
    renderer.renderFrame();
    // The textures' upload, which the first frame finishes, counts as upload, not as render.
    const double firstFrameMs = msSince(t) - renderer.textureUploadMs();
    std::vector<double> frameMs;
    for (uint32_t f = 1; f < args.frames; ++f) {
        const auto ft = Clock::now();
        renderer.renderFrame();
        frameMs.push_back(msSince(ft));
    }

    t = Clock::now();
    if (renderOptions.floatTarget) {
        RgbaFloatImage image = renderer.readFloat();
        for (float v : image.pixels) result.nonFiniteValues += !std::isfinite(v);
        stats["non_finite_values"] = result.nonFiniteValues;
        writeHdr(args.floatOutput, image);
    } else if (job.expected.empty()) {
        // Nothing compares the image: its rows go from the staging buffer into the PNG as they
        // come, with no whole copy in memory.
        writePngRows(job.output, size.width, size.height, [&](const Rgba8RowSink& sink) { renderer.readRgba8Rows(sink); });
    } else {
        result.image = renderer.readRgba8();
        if (!job.output.empty()) writePng(job.output, result.image);
    }
    const double readbackMs = msSince(t);
    if (!args.dumpMaps.empty() && resources.maps()) resources.maps()->dump(args.dumpMaps, planOptions.color);

    stats["scene"] = job.scene;
    stats["output"] = job.output;
    stats["width"] = size.width;
    stats["height"] = size.height;
    stats["samples"] = renderer.target().samples;
    stats["passes"] = nlohmann::json::array();
    for (const auto& p : renderer.lastPasses()) stats["passes"].push_back({{"name", p.name}, {"kind", p.kind}, {"ms", p.ms}});
    stats["pipelines"] = pipelinesJson(plan);
    stats["maps"] = resources.mapsJson();
    const ShaderCompilerStats& shaders = compiler.stats();
    stats["shaders"] = {{"compiled", shaders.compiled - shadersBefore.compiled},
                        {"cached", shaders.cached - shadersBefore.cached},
                        {"reused", shaders.reused - shadersBefore.reused},
                        {"damaged", shaders.damaged - shadersBefore.damaged}};
    stats["plan"] = plan.toJson();
    stats["memory"] = renderer.memoryJson();
    stats["geometry"] = resources.geometryJson();
    stats["counters"] = {{"pipelines_created", renderer.counters().pipelinesCreated},
                         {"descriptor_sets_allocated", renderer.counters().descriptorSetsAllocated},
                         {"frames", renderer.counters().frames},
                         {"steady_state_allocations", renderer.counters().steadyStateAllocations}};
    nlohmann::json timings = {{"load", loadMs},
                              {"compile", (shaders.compileMs - shadersBefore.compileMs) + renderer.pipelineCreateMs()},
                              {"upload", resources.uploadMs() + renderer.textureUploadMs()},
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
    return result;
}

} // namespace obscura::render_tool
