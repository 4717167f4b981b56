#pragma once
// What a render will allocate on the device, estimated from the scene and its plan before
// anything is allocated, and the checks against the device's limits and a memory budget
// (obscura-render --memory-budget). Both throw InputError: the input asked for too much.
#include <cstdint>
#include <string>

#include <vulkan/vulkan.h>

#include "render/render_plan.h"
#include "scene/scene.h"

namespace obscura {

struct ResourceEstimate {
    uint64_t target = 0;   // colour, MSAA colour, depth, readback staging
    uint64_t images = 0;   // scene textures with their mip chains, and their upload staging
    uint64_t maps = 0;     // generated maps (with mip chains)
    uint64_t geometry = 0; // vertex and index buffers
    uint64_t total() const { return target + images + maps + geometry; }
    std::string describe() const;
};

ResourceEstimate estimateResources(const scene::Scene& scene, const RenderPlan& plan, uint32_t width, uint32_t height,
                                   uint32_t samples, bool floatTarget);

// Refuses a render whose estimate exceeds budgetBytes; `name` (the scene file) opens the message.
void checkMemoryBudget(const ResourceEstimate& estimate, uint64_t budgetBytes, const std::string& name);

// Refuses an output size, image or map beyond the device's image and framebuffer limits.
void checkDeviceLimits(const VkPhysicalDeviceLimits& limits, const scene::Scene& scene, const RenderPlan& plan, uint32_t width,
                       uint32_t height);

} // namespace obscura
