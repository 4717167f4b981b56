#pragma once
// The offscreen colour + depth target (with an MSAA colour image resolved into it when
// samples > 1), reused across frames.
#include "vk/context.h"
#include "vk/resources.h"

namespace obscura {

struct RenderTarget {
    Image color;     // single-sample, what is read back or presented
    Image colorMsaa; // only when samples > 1
    Image depth;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    uint32_t width = 0, height = 0;

    RenderTarget() = default;
    RenderTarget(VulkanContext& ctx, uint32_t width, uint32_t height, VkFormat colorFormat, uint32_t samples);
    VkFormat colorFormat() const { return color.desc.format; }
    int64_t bytes() const { return int64_t(color.bytes + colorMsaa.bytes + depth.bytes); }
};

} // namespace obscura
