#include "vk/commands.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "util/error.h"
#include "vk/check.h"
#include "vk/fault_injection.h"

namespace obscura {

Unique<VkCommandPool> createCommandPool(VulkanContext& ctx) {
    VkDevice device = ctx.device();
    VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    poolInfo.queueFamilyIndex = ctx.queueFamily();
    VkCommandPool pool = VK_NULL_HANDLE;
    VK_CHECK(vkCreateCommandPool(device, &poolInfo, nullptr, &pool));
    return Unique<VkCommandPool>(pool, [device](VkCommandPool p) { vkDestroyCommandPool(device, p, nullptr); });
}

VkCommandBuffer allocateCommandBuffer(VulkanContext& ctx, VkCommandPool pool) {
    VkCommandBufferAllocateInfo allocInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    allocInfo.commandPool = pool;
    allocInfo.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    allocInfo.commandBufferCount = 1;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VK_CHECK(vkAllocateCommandBuffers(ctx.device(), &allocInfo, &cmd));
    return cmd; // freed with its pool
}

Unique<VkFence> createFence(VulkanContext& ctx) {
    VkDevice device = ctx.device();
    VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VkFence fence = VK_NULL_HANDLE;
    VK_CHECK(vkCreateFence(device, &fenceInfo, nullptr, &fence));
    return Unique<VkFence>(fence, [device](VkFence f) { vkDestroyFence(device, f, nullptr); });
}

Unique<VkSemaphore> createSemaphore(VulkanContext& ctx) {
    VkDevice device = ctx.device();
    VkSemaphoreCreateInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    VkSemaphore semaphore = VK_NULL_HANDLE;
    VK_CHECK(vkCreateSemaphore(device, &info, nullptr, &semaphore));
    return Unique<VkSemaphore>(semaphore, [device](VkSemaphore s) { vkDestroySemaphore(device, s, nullptr); });
}

CommandRunner::CommandRunner(VulkanContext& ctx) : ctx_(ctx) {
    pool_ = createCommandPool(ctx);
    cmd_ = allocateCommandBuffer(ctx, pool_);
    fence_ = createFence(ctx);
}

void beginOneTimeCommands(VkCommandBuffer cmd) {
    VK_CHECK(vkResetCommandBuffer(cmd, 0));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
}

void CommandRunner::run(const std::function<void(VkCommandBuffer)>& work) {
    beginOneTimeCommands(cmd_);
    work(cmd_);
    VK_CHECK(vkEndCommandBuffer(cmd_));
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cmd_;
    VkFence fence = fence_;
    VK_CHECK(vkResetFences(ctx_.device(), 1, &fence));
    VkResult submitted = injectedFault(VulkanCall::Submit);
    if (submitted == VK_SUCCESS) submitted = vkQueueSubmit(ctx_.queue(), 1, &submit, fence);
    if (submitted != VK_SUCCESS) throwVulkanError("vkQueueSubmit", submitted, __FILE__, __LINE__);
    VkResult waited = vkWaitForFences(ctx_.device(), 1, &fence, VK_TRUE, UINT64_MAX);
    // An injected loss comes after the wait, so nothing in flight is destroyed under the device.
    if (waited == VK_SUCCESS) waited = injectedFault(VulkanCall::Wait);
    if (waited != VK_SUCCESS) throwVulkanError("vkWaitForFences", waited, __FILE__, __LINE__);
}

namespace {
// One barrier (memory or image) in one vkCmdPipelineBarrier2.
void recordDependency(VkCommandBuffer cmd, const VkMemoryBarrier2* memory, const VkImageMemoryBarrier2* image) {
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.memoryBarrierCount = memory ? 1 : 0;
    dep.pMemoryBarriers = memory;
    dep.imageMemoryBarrierCount = image ? 1 : 0;
    dep.pImageMemoryBarriers = image;
    vkCmdPipelineBarrier2(cmd, &dep);
}

void imageBarrier(VkCommandBuffer cmd, VkImage image, const LayoutTransition& t, VkImageSubresourceRange range) {
    const VkImageMemoryBarrier2 barrier{.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2,
                                        .srcStageMask = t.srcStage,
                                        .srcAccessMask = t.srcAccess,
                                        .dstStageMask = t.dstStage,
                                        .dstAccessMask = t.dstAccess,
                                        .oldLayout = t.from,
                                        .newLayout = t.to,
                                        .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                        .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                        .image = image,
                                        .subresourceRange = range};
    recordDependency(cmd, nullptr, &barrier);
}
} // namespace

void transitionImage(VkCommandBuffer cmd, const Image& image, const LayoutTransition& t, uint32_t baseMip, uint32_t mipCount) {
    imageBarrier(cmd, image.image, t, {image.aspect, baseMip, mipCount, 0, VK_REMAINING_ARRAY_LAYERS});
}

void transitionImage(VkCommandBuffer cmd, VkImage image, const LayoutTransition& t) {
    imageBarrier(cmd, image, t, {VK_IMAGE_ASPECT_COLOR_BIT, 0, VK_REMAINING_MIP_LEVELS, 0, VK_REMAINING_ARRAY_LAYERS});
}

void memoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                   VkAccessFlags2 dstAccess) {
    const VkMemoryBarrier2 barrier{.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER_2,
                                   .srcStageMask = srcStage,
                                   .srcAccessMask = srcAccess,
                                   .dstStageMask = dstStage,
                                   .dstAccessMask = dstAccess};
    recordDependency(cmd, &barrier, nullptr);
}

void uploadImage(CommandRunner& runner, Image& image, const void* data, size_t bytes, const std::vector<size_t>& levelOffsets) {
    if (levelOffsets.size() != image.desc.mipLevels)
        throw DeviceError("uploadImage: " + std::to_string(levelOffsets.size()) + " level offsets for an image of " +
                          std::to_string(image.desc.mipLevels) + " mip levels");
    VulkanContext& ctx = runner.context();
    Buffer staging = createBuffer(ctx, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::HostVisible);
    std::memcpy(staging.mapped, data, bytes);
    std::vector<VkBufferImageCopy> regions;
    for (uint32_t level = 0; level < image.desc.mipLevels; ++level) {
        VkBufferImageCopy region{};
        region.bufferOffset = levelOffsets[level];
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, image.desc.layers};
        region.imageExtent = {std::max(1u, image.desc.width >> level), std::max(1u, image.desc.height >> level), 1};
        regions.push_back(region);
    }
    runner.run([&](VkCommandBuffer cmd) {
        transitionImage(cmd, image,
                        {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT,
                         VK_PIPELINE_STAGE_2_TRANSFER_BIT, 0, VK_ACCESS_2_TRANSFER_WRITE_BIT});
        vkCmdCopyBufferToImage(cmd, staging.buffer, image.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, uint32_t(regions.size()),
                               regions.data());
        transitionImage(cmd, image,
                        {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                         VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                         VK_ACCESS_2_SHADER_READ_BIT});
    });
}

void uploadBuffer(CommandRunner& runner, Buffer& dst, const void* data, size_t bytes) {
    if (bytes == 0) return;
    if (dst.mapped) {
        std::memcpy(dst.mapped, data, bytes);
        return;
    }
    Buffer staging = createBuffer(runner.context(), bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::HostVisible);
    std::memcpy(staging.mapped, data, bytes);
    runner.run([&](VkCommandBuffer cmd) {
        VkBufferCopy copy{0, 0, bytes};
        vkCmdCopyBuffer(cmd, staging.buffer, dst.buffer, 1, &copy);
    });
}

std::vector<uint8_t> readImage(CommandRunner& runner, const Image& image, VkImageLayout layout, uint32_t layer, uint32_t mip) {
    const uint32_t w = std::max(1u, image.desc.width >> mip), h = std::max(1u, image.desc.height >> mip);
    const size_t rowBytes = size_t(w) * bytesPerTexel(image.desc.format);
    std::vector<uint8_t> out;
    out.reserve(rowBytes * h);
    // One band: the whole image in one submission.
    readImageBands(
        runner, image, layout, rowBytes * h,
        [&](const uint8_t* rows, uint32_t, uint32_t rowCount) { out.insert(out.end(), rows, rows + rowCount * rowBytes); }, layer,
        mip);
    return out;
}

void readImageBands(CommandRunner& runner, const Image& image, VkImageLayout layout, size_t bandBytes, const ImageBandSink& sink,
                    uint32_t layer, uint32_t mip) {
    const uint32_t w = std::max(1u, image.desc.width >> mip), h = std::max(1u, image.desc.height >> mip);
    const size_t rowBytes = size_t(w) * bytesPerTexel(image.desc.format);
    const uint32_t bandRows = uint32_t(std::clamp<size_t>(bandBytes / rowBytes, 1, h));
    Buffer staging =
        createBuffer(runner.context(), rowBytes * bandRows, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::HostVisible);
    for (uint32_t firstRow = 0; firstRow < h; firstRow += bandRows) {
        const uint32_t rowCount = std::min(bandRows, h - firstRow);
        runner.run([&](VkCommandBuffer cmd) {
            const VkPipelineStageFlags2 all = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
            transitionImage(cmd, image,
                            {layout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, all, VK_PIPELINE_STAGE_2_TRANSFER_BIT,
                             VK_ACCESS_2_MEMORY_WRITE_BIT, VK_ACCESS_2_TRANSFER_READ_BIT});
            VkBufferImageCopy region{};
            region.imageSubresource = {image.aspect, mip, layer, 1};
            region.imageOffset = {0, int32_t(firstRow), 0};
            region.imageExtent = {w, rowCount, 1};
            vkCmdCopyImageToBuffer(cmd, image.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, staging.buffer, 1, &region);
            transitionImage(cmd, image,
                            {VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, layout, VK_PIPELINE_STAGE_2_TRANSFER_BIT, all,
                             VK_ACCESS_2_TRANSFER_READ_BIT, VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT});
            memoryBarrier(cmd, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                          VK_ACCESS_2_HOST_READ_BIT);
        });
        sink(static_cast<const uint8_t*>(staging.mapped), firstRow, rowCount);
    }
}

GpuTimer::GpuTimer(VulkanContext& ctx, uint32_t maxIntervals) : ctx_(ctx), count_(maxIntervals * 2) {
    supported_ = ctx.timestampsSupported();
    if (!supported_) return;
    VkDevice device = ctx.device();
    VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    info.queryCount = count_;
    VkQueryPool pool = VK_NULL_HANDLE;
    VK_CHECK(vkCreateQueryPool(device, &info, nullptr, &pool));
    pool_ = Unique<VkQueryPool>(pool, [device](VkQueryPool p) { vkDestroyQueryPool(device, p, nullptr); });
}

void GpuTimer::reset(VkCommandBuffer cmd) {
    if (supported_) vkCmdResetQueryPool(cmd, pool_, 0, count_);
}
void GpuTimer::begin(VkCommandBuffer cmd, uint32_t interval) {
    if (supported_) vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, pool_, interval * 2);
}
void GpuTimer::end(VkCommandBuffer cmd, uint32_t interval) {
    if (supported_) vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT, pool_, interval * 2 + 1);
}
double GpuTimer::ms(uint32_t interval) {
    if (!supported_) return -1.0;
    uint64_t t[2] = {0, 0};
    VkResult r =
        vkGetQueryPoolResults(ctx_.device(), pool_, interval * 2, 2, sizeof(t), t, sizeof(uint64_t), VK_QUERY_RESULT_64_BIT);
    if (r != VK_SUCCESS) return -1.0;
    return double(t[1] - t[0]) * ctx_.limits().timestampPeriod * 1e-6;
}

} // namespace obscura
