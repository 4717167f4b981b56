#include "render/render_target.h"

#include "util/error.h"

namespace obscura {

RenderTarget::RenderTarget(VulkanContext& ctx, uint32_t w, uint32_t h, VkFormat colorFormat, uint32_t requestedSamples)
    : width(w), height(h) {
    const auto& limits = ctx.limits();
    if (w == 0 || h == 0 || w > limits.maxFramebufferWidth || h > limits.maxFramebufferHeight)
        throw InputError("output size " + std::to_string(w) + "x" + std::to_string(h) + " is outside this device's limit of 1.." +
                         std::to_string(limits.maxFramebufferWidth) + "x" + std::to_string(limits.maxFramebufferHeight));
    samples = ctx.supportedSampleCount(requestedSamples);
    ImageDesc c;
    c.width = w;
    c.height = h;
    c.format = colorFormat;
    c.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    color = createImage(ctx, c);
    if (samples != VK_SAMPLE_COUNT_1_BIT) {
        ImageDesc m = c;
        m.samples = samples;
        m.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT;
        colorMsaa = createImage(ctx, m);
    }
    ImageDesc d;
    d.width = w;
    d.height = h;
    d.format = VK_FORMAT_D32_SFLOAT;
    d.samples = samples;
    d.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
    depth = createImage(ctx, d);
}

} // namespace obscura
