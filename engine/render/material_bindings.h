#pragma once
// Set 1 of the mesh pipelines: each drawn material's uniform block (GpuMaterialData) and the
// textures it samples (bindings from shaders/shader_interface.h). Part of the uniforms follow
// the view (eye planes given in world space, cube lookups in world space), so update() writes
// them again for each frame's view.
#include <vector>

#include "render/camera.h"
#include "render/gpu_scene.h"
#include "render/gpu_types.h"
#include "render/render_plan.h"
#include "scene/scene.h"
#include "vk/handle.h"
#include "vk/resources.h"

namespace obscura {

class MapPasses;

class MaterialBindings {
public:
    // Writes every binding of every drawn material once: its scene textures, the maps and tables
    // `maps` builds for it (null where the plan has none), the placeholder for what it does not
    // sample. The maps' images exist before this; they are built later, before the first frame.
    MaterialBindings(VulkanContext& ctx, const scene::Scene& scene, const RenderPlan& plan, GpuScene& gpuScene,
                     const MapPasses* maps);
    // The material uniforms for a frame seen through `view`.
    void update(const ViewSetup& view);

    VkDescriptorSetLayout layout() const { return layout_; }
    // -1: the default material; VK_NULL_HANDLE for a material nothing draws.
    VkDescriptorSet set(int material) const { return sets_[size_t(material + 1)]; }
    uint32_t setsAllocated() const { return setsAllocated_; }

private:
    class SampledImages;
    void sceneTexturesOf(int material, GpuScene& gpuScene, SampledImages& images) const;
    void generatedMapsOf(int material, const MapPasses& maps, SampledImages& images) const;
    VulkanContext& ctx_;
    const scene::Scene& scene_;
    const RenderPlan& plan_;
    Unique<VkDescriptorSetLayout> layout_;
    std::vector<DescriptorSet> sets_; // indexed by material + 1
    Buffer buffer_;
    VkDeviceSize stride_ = 0;
    uint32_t setsAllocated_ = 0;
};

} // namespace obscura
