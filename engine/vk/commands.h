#pragma once
// Recording and submitting work: one-shot submissions that wait for completion, layout
// barriers, uploads (every mip level given) and readback.
#include <cstdint>
#include <functional>
#include <vector>

#include <vulkan/vulkan.h>

#include "vk/context.h"
#include "vk/handle.h"
#include "vk/resources.h"

namespace obscura {

class CommandRunner {
public:
    explicit CommandRunner(VulkanContext& ctx);
    // Records `work` into a fresh command buffer, submits it and waits for it to finish.
    void run(const std::function<void(VkCommandBuffer)>& work);
    VulkanContext& context() { return ctx_; }

private:
    VulkanContext& ctx_;
    Unique<VkCommandPool> pool_;
    VkCommandBuffer cmd_ = VK_NULL_HANDLE;
    Unique<VkFence> fence_;
};

// Resets `cmd` and begins it for one submission (its pool must allow resetting buffers).
void beginOneTimeCommands(VkCommandBuffer cmd);

// The command objects every submitter needs, owned.
Unique<VkCommandPool> createCommandPool(VulkanContext& ctx); // resettable buffers, the context's queue family
VkCommandBuffer allocateCommandBuffer(VulkanContext& ctx, VkCommandPool pool);
Unique<VkFence> createFence(VulkanContext& ctx);
Unique<VkSemaphore> createSemaphore(VulkanContext& ctx);

struct LayoutTransition {
    VkImageLayout from, to;
    VkPipelineStageFlags2 srcStage, dstStage;
    VkAccessFlags2 srcAccess, dstAccess;
};
void transitionImage(VkCommandBuffer cmd, const Image& image, const LayoutTransition& t, uint32_t baseMip = 0,
                     uint32_t mipCount = VK_REMAINING_MIP_LEVELS);
// The same for an image Obscura does not own (a swapchain image): colour, all mips and layers.
void transitionImage(VkCommandBuffer cmd, VkImage image, const LayoutTransition& t);
void memoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                   VkAccessFlags2 dstAccess);

// Copies `data` into every mip level of the image in one copy, one region a level (level l's
// layers, tightly packed, layer after layer, start at levelOffsets[l]; one offset per level of
// the image), and leaves it SHADER_READ_ONLY_OPTIMAL. image/mip_chain.h computes the levels.
void uploadImage(CommandRunner& runner, Image& image, const void* data, size_t bytes,
                 const std::vector<size_t>& levelOffsets = {0});

void uploadBuffer(CommandRunner& runner, Buffer& dst, const void* data, size_t bytes);

// Reads mip `mip` of layer `layer` back to host memory, tightly packed; the image must be in
// `layout` and is returned to it.
std::vector<uint8_t> readImage(CommandRunner& runner, const Image& image, VkImageLayout layout, uint32_t layer = 0,
                               uint32_t mip = 0);

// Receives `rowCount` tightly packed rows starting at row `firstRow`; the memory is valid only
// during the call.
using ImageBandSink = std::function<void(const uint8_t* rows, uint32_t firstRow, uint32_t rowCount)>;
// The same readback in bands of whole rows, top first, each copied through one host-visible
// staging buffer of at most `bandBytes` (at least one row) that is reused for every band, so
// no whole copy of the image is ever held: one submission per band.
void readImageBands(CommandRunner& runner, const Image& image, VkImageLayout layout, size_t bandBytes, const ImageBandSink& sink,
                    uint32_t layer = 0, uint32_t mip = 0);

// Device-time measurement with timestamp queries; falls back to nothing (ms() < 0) when the
// queue has no timestamps.
class GpuTimer {
public:
    GpuTimer(VulkanContext& ctx, uint32_t maxIntervals);
    void reset(VkCommandBuffer cmd);
    void begin(VkCommandBuffer cmd, uint32_t interval);
    void end(VkCommandBuffer cmd, uint32_t interval);
    double ms(uint32_t interval); // call after the work completed
    bool supported() const { return supported_; }

private:
    VulkanContext& ctx_;
    Unique<VkQueryPool> pool_;
    uint32_t count_ = 0;
    bool supported_ = false;
};

} // namespace obscura
