#include <chrono>
#include <cmath>
#include <cstdio>

#include "bench.h"
#include "render/maps/map_passes.h"

namespace obscura::bench {

using Clock = std::chrono::steady_clock;
static double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

void progress(const std::string& line) {
    std::fprintf(stderr, "%s\n", line.c_str());
    std::fflush(stderr);
}

bool selected(const Config& c, const std::string& technique, const std::string& name) {
    return c.only.empty() || technique.find(c.only) != std::string::npos || name.find(c.only) != std::string::npos;
}

static nlohmann::json spreadJson(const Spread& s) {
    return {{"median", s.median}, {"q1", s.q1}, {"q3", s.q3}, {"min", s.min}, {"max", s.max}};
}

nlohmann::json toJson(const CaseResult& r) {
    nlohmann::json j;
    j["technique"] = r.technique;
    j["name"] = r.name;
    j["settings"] = r.settings;
    if (r.hasError)
        j["error"] = {{"space", r.errorSpace},       {"rmse", r.error.rmse},        {"max", r.error.maxError},
                      {"over_1_255", r.error.over1}, {"over_3_255", r.error.over3}, {"pixels", r.error.pixels}};
    j["frame_ms"] = {{"wall", spreadJson(r.frame.wallMs)},
                     {"device", spreadJson(r.frame.deviceMs)},
                     {"scene_pass_device", spreadJson(r.frame.sceneMs)}};
    j["one_off_ms"] = {{"compile", r.oneOff.compileMs},
                       {"pipeline_create", r.oneOff.pipelineMs},
                       {"first_frame", r.oneOff.firstFrameMs},
                       {"first_frame_map_passes", r.oneOff.firstMapsMs},
                       {"map_build_steady", spreadJson(r.oneOff.mapBuildMs)}};
    if (!r.extra.empty()) j["extra"] = r.extra;
    return j;
}

void measure(VulkanContext& ctx, ShaderCompiler& compiler, const scene::Scene& scene, const PlanOptions& planOptions,
             const RenderOptions& render, const MeasureOptions& mo, CaseResult& out,
             const std::function<void(FrameRenderer&)>& afterFirstFrame) {
    const RenderPlan plan = buildRenderPlan(scene, planOptions);
    const double compileBefore = compiler.stats().compileMs;
    SceneResources resources(ctx, compiler, scene, plan);
    FrameRenderer renderer(resources, render);
    out.oneOff.compileMs = compiler.stats().compileMs - compileBefore;
    out.oneOff.pipelineMs = renderer.pipelineCreateMs();
    auto t = Clock::now();
    renderer.renderFrame();
    out.oneOff.firstFrameMs = msSince(t);
    for (const auto& p : renderer.lastPasses())
        if (p.kind == "compute") out.oneOff.firstMapsMs += p.ms;
    if (afterFirstFrame) afterFirstFrame(renderer);
    for (int i = 0; i < mo.warmup; ++i) renderer.renderFrame();
    std::vector<double> wall, device, scenePass;
    for (int i = 0; i < mo.runs; ++i) {
        t = Clock::now();
        renderer.renderFrame();
        wall.push_back(msSince(t));
        double d = 0, s = 0;
        for (const auto& p : renderer.lastPasses()) {
            d += p.ms;
            if (p.kind == "graphics") s += p.ms;
        }
        device.push_back(d);
        scenePass.push_back(s);
    }
    out.frame = {spreadOf(wall), spreadOf(device), spreadOf(scenePass)};
    if (mo.timeMapRebuilds && resources.maps()) {
        std::vector<double> builds;
        for (int i = 0; i < std::max(3, mo.runs / 2); ++i) {
            resources.maps()->invalidate();
            renderer.renderFrame();
            double m = 0;
            for (const auto& p : renderer.lastPasses())
                if (p.kind == "compute") m += p.ms;
            builds.push_back(m);
        }
        out.oneOff.mapBuildMs = spreadOf(builds);
    }
    out.extra["memory"] = renderer.memoryJson();
    out.extra["steady_state_allocations"] = renderer.counters().steadyStateAllocations;
    out.extra["pipelines"] = plan.pipelines.size();
}

int sphereSlicesForTriangles(int triangles) {
    // slices * stacks * 2 - 2 * slices triangles with stacks = slices / 2: about slices^2.
    return std::max(8, int(std::lround(std::sqrt(double(triangles)))));
}

scene::Scene singleMeshScene(scene::Primitive mesh, const scene::Material& material, glm::vec3 eye, glm::vec3 target,
                             float yfov) {
    scene::Scene s;
    s.source = "obscura-bench (in memory)";
    s.boundsMin = mesh.boundsMin;
    s.boundsMax = mesh.boundsMax;
    mesh.material = 0;
    scene::Mesh m;
    m.primitives.push_back(std::move(mesh));
    s.meshes.push_back(std::move(m));
    s.instances.push_back({0, 0, glm::mat4(1)});
    s.materials.push_back(material);
    s.cameras.push_back(scene::cameraLookingAt(eye, target, yfov, 0.1f, 200.0f));
    return s;
}

glm::dvec3 eyeRay(const ViewSetup& view, double px, double py, uint32_t width, uint32_t height) {
    const glm::dmat4 inv = glm::inverse(glm::dmat4(view.projection));
    const glm::dvec4 ndc(2.0 * px / double(width) - 1.0, 2.0 * py / double(height) - 1.0, 0.5, 1.0);
    const glm::dvec4 p = inv * ndc;
    return glm::normalize(glm::dvec3(p) / p.w);
}

} // namespace obscura::bench
