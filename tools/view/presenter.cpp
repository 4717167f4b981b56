#include "presenter.h"

#include <cstring>

#include "util/error.h"
#include "vk/check.h"

namespace obscura::view {

PresentPath presentPathFromString(const std::string& name) {
    if (name == "auto") return PresentPath::Auto;
    if (name == "swapchain") return PresentPath::Swapchain;
    if (name == "shm") return PresentPath::Shm;
    throw InputError("--present-path: expected auto, swapchain or shm, got '" + name + "'");
}

const char* presentPathName(PresentPath path) {
    switch (path) {
    case PresentPath::Swapchain: return "swapchain";
    case PresentPath::Shm: return "shm";
    case PresentPath::Auto: break;
    }
    return "auto";
}

PresentTimings& PresentTimings::operator+=(const PresentTimings& o) {
    copyMs += o.copyMs;
    overlayMs += o.overlayMs;
    readbackMs += o.readbackMs;
    hostCopyMs += o.hostCopyMs;
    serverWaitMs += o.serverWaitMs;
    handOverMs += o.handOverMs;
    blitted = blitted || o.blitted;
    return *this;
}

PresentTimings PresentTimings::dividedBy(double n) const {
    PresentTimings t = *this;
    if (n <= 0) return t;
    t.copyMs /= n, t.overlayMs /= n, t.readbackMs /= n, t.hostCopyMs /= n, t.serverWaitMs /= n, t.handOverMs /= n;
    return t;
}

bool recordCopyIntoPresented(VkCommandBuffer cmd, VkPhysicalDevice physicalDevice, const Image& source, VkImage target,
                             VkFormat format, VkExtent2D extent) {
    const bool sameSize = source.desc.width == extent.width && source.desc.height == extent.height;
    if (sameSize && source.desc.format == format) { // the texels as they are: a copy, no shader
        VkImageCopy region{};
        region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.extent = {extent.width, extent.height, 1};
        vkCmdCopyImage(cmd, source.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                       &region);
        return false;
    }
    VkImageBlit region{};
    region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.srcOffsets[1] = {int32_t(source.desc.width), int32_t(source.desc.height), 1};
    region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.dstOffsets[1] = {int32_t(extent.width), int32_t(extent.height), 1};
    // Same size: NEAREST converts texels exactly. A smaller render (render scale) is filtered up.
    VkFormatProperties sourceFormat;
    vkGetPhysicalDeviceFormatProperties(physicalDevice, source.desc.format, &sourceFormat);
    const bool linear = !sameSize && (sourceFormat.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT);
    vkCmdBlitImage(cmd, source.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                   &region, linear ? VK_FILTER_LINEAR : VK_FILTER_NEAREST);
    return true;
}

Unique<VkRenderPass> createOverlayPass(VkDevice device, VkFormat format) {
    VkAttachmentDescription attachment{};
    attachment.format = format;
    attachment.samples = VK_SAMPLE_COUNT_1_BIT;
    attachment.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    attachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    attachment.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    attachment.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    attachment.initialLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    attachment.finalLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    VkAttachmentReference colorRef{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = 1;
    subpass.pColorAttachments = &colorRef;
    VkRenderPassCreateInfo rp{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
    rp.attachmentCount = 1;
    rp.pAttachments = &attachment;
    rp.subpassCount = 1;
    rp.pSubpasses = &subpass;
    VkRenderPass pass = VK_NULL_HANDLE;
    VK_CHECK(vkCreateRenderPass(device, &rp, nullptr, &pass));
    return Unique<VkRenderPass>(pass, [device](VkRenderPass p) { vkDestroyRenderPass(device, p, nullptr); });
}

Rgba8Image capturedPixels(const void* pixels, uint32_t width, uint32_t height, size_t rowBytes, bool bgra) {
    Rgba8Image out;
    out.width = width;
    out.height = height;
    out.pixels.resize(size_t(width) * height * 4);
    for (uint32_t y = 0; y < height; ++y)
        std::memcpy(&out.pixels[size_t(y) * width * 4], static_cast<const uint8_t*>(pixels) + y * rowBytes, size_t(width) * 4);
    if (bgra)
        for (size_t p = 0; p < out.pixels.size(); p += 4) std::swap(out.pixels[p], out.pixels[p + 2]);
    return out;
}

} // namespace obscura::view
