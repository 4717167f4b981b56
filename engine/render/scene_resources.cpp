#include "render/scene_resources.h"

#include <chrono>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "raytrace/ray_scene.h"
#include "render/maps/map_passes.h"
#include "render/maps/scene_cube_pass.h"

namespace obscura {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point start) { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); }

} // namespace

SceneResources::SceneResources(VulkanContext& ctx, ShaderCompiler& compiler, const scene::Scene& scene, const RenderPlan& plan)
    : ctx_(ctx), compiler_(compiler), scene_(scene), plan_(plan), runner_(ctx), lights_(scene.lights) {
    const auto start = Clock::now();
    gpuScene_ = std::make_unique<GpuScene>(ctx, runner_, scene, plan_.options.color);
    if (plan_.rayTracing)
        rayScene_ = std::make_unique<raytrace::RayScene>(ctx, scene, VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT);
    uploadMs_ = msSince(start);
    // In one direction, each made once with what it needs: the scene cube's image, the maps
    // (sampling it), the draws with their material bindings (sampling the maps), then the
    // cube's own draws. The cube and the maps are built later, by recordMapBuilds.
    if (plan_.sceneEnvironment) sceneCube_ = std::make_unique<SceneCubePass>(ctx, compiler, scene);
    if (!plan_.maps.empty() || !plan_.shadingTables.empty())
        maps_ = std::make_unique<MapPasses>(ctx, compiler, runner_, *gpuScene_, scene, plan_, sceneCube_.get());
    const auto drawsStart = Clock::now();
    draws_ = std::make_unique<SceneDraws>(ctx, compiler, scene, plan_, *gpuScene_, rayScene_.get(), maps_.get());
    uploadMs_ += msSince(drawsStart); // the upload: the scene on the device and its draws
    if (sceneCube_) sceneCube_->drawWith(*draws_);
}

SceneResources::~SceneResources() { vkDeviceWaitIdle(ctx_.device()); }

void SceneResources::setLights(const std::vector<scene::Light>& lights) {
    if (lightKindsOf(lights) != plan_.lights)
        throw std::invalid_argument("SceneResources::setLights: the number or kinds of the lights differ from those the "
                                    "render plan compiled in (build a new plan and SceneResources)");
    lights_ = lights;
}

void SceneResources::prepareFrame(const ViewSetup& view) {
    draws_->materials().update(view);
    if (rayScene_) rayScene_->update(view, lights_);
}

void SceneResources::recordMapBuilds(VkCommandBuffer cmd, const ViewSetup& view, GpuTimer& timer, uint32_t& interval,
                                     std::vector<PassTiming>& passes) {
    if (sceneCube_) sceneCube_->record(cmd, lights_, timer, interval, passes);
    if (maps_) maps_->record(cmd, view, lights_, timer, interval, passes);
}

void SceneResources::noteTimings(const std::vector<PassTiming>& passes) {
    if (maps_) maps_->noteTimings(passes);
}

nlohmann::json SceneResources::mapsJson() const { return maps_ ? maps_->toJson() : nlohmann::json::array(); }

nlohmann::json SceneResources::geometryJson() const {
    nlohmann::json j;
    j["mesh_instances"] = scene_.instances.size();
    j["draws_per_pass"] = gpuScene_->draws().size();
    j["instanced_draws"] = gpuScene_->instancedDraws();
    j["instances_in_instanced_draws"] = gpuScene_->instancesInInstancedDraws();
    return j;
}

} // namespace obscura
