#pragma once
// Loads, plans and renders one scene on a shared device; writes its PNG (or --float-output).
#include <nlohmann/json.hpp>

#include "image/image_io.h"
#include "jobs.h"
#include "options.h"
#include "scene_prefetch.h"
#include "render/camera.h"
#include "render/render_plan.h"
#include "scene/gltf_loader.h"
#include "vk/context.h"
#include "vk/shader_compiler.h"

namespace obscura::render_tool {

struct RenderedJob {
    nlohmann::json stats;
    Rgba8Image image;           // only for a job with an expected image (read whole to compare)
    size_t nonFiniteValues = 0; // NaN/Inf in the float target
};

// Plans and renders `loaded` (job.scene, read by a ScenePrefetch) with job.settings. Throws InputError (bad scene)
// or DeviceError.
RenderedJob renderJob(VulkanContext& ctx, ShaderCompiler& compiler, const Arguments& args, const Job& job,
                      const LoadedScene& loaded);

scene::LoadOptions loadOptionsFor(const Arguments& args);
PlanOptions planOptionsFor(const SceneSettings& settings);
// --width/--height as given; a missing side follows the camera's aspectRatio (width 1024 by default).
OutputSize outputSizeFor(const SceneSettings& settings, const scene::Scene& scene);

} // namespace obscura::render_tool
