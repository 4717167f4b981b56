#include "swapchain.h"

#include <algorithm>

#include "util/error.h"
#include "util/log.h"
#include "vk/check.h"
#include "vk/resources.h"

namespace obscura::view {
namespace {

bool isSrgb(VkFormat f) {
    return f == VK_FORMAT_B8G8R8A8_SRGB || f == VK_FORMAT_R8G8B8A8_SRGB || f == VK_FORMAT_A8B8G8R8_SRGB_PACK32;
}

VkPresentModeKHR toVulkan(PresentModeChoice mode) {
    switch (mode) {
    case PresentModeChoice::Mailbox: return VK_PRESENT_MODE_MAILBOX_KHR;
    case PresentModeChoice::Immediate: return VK_PRESENT_MODE_IMMEDIATE_KHR;
    case PresentModeChoice::Fifo: break;
    }
    return VK_PRESENT_MODE_FIFO_KHR;
}

} // namespace

PresentModeChoice presentModeFromString(const std::string& name) {
    if (name == "fifo") return PresentModeChoice::Fifo;
    if (name == "mailbox") return PresentModeChoice::Mailbox;
    if (name == "immediate") return PresentModeChoice::Immediate;
    throw InputError("--present: expected fifo, mailbox or immediate, got '" + name + "'");
}

bool isBgra(VkFormat format) { return format == VK_FORMAT_B8G8R8A8_SRGB || format == VK_FORMAT_B8G8R8A8_UNORM; }

VkSurfaceFormatKHR chooseSurfaceFormat(VkPhysicalDevice physicalDevice, VkSurfaceKHR surface, bool srgb) {
    uint32_t count = 0;
    VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(physicalDevice, surface, &count, nullptr));
    std::vector<VkSurfaceFormatKHR> formats(count);
    VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(physicalDevice, surface, &count, formats.data()));
    if (formats.empty()) throw DeviceError("the window surface reports no formats");
    const VkFormat preferred[] = {srgb ? VK_FORMAT_B8G8R8A8_SRGB : VK_FORMAT_B8G8R8A8_UNORM,
                                  srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM};
    for (VkFormat want : preferred)
        for (const auto& f : formats)
            if (f.format == want && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) return f;
    for (const auto& f : formats)
        if (isSrgb(f.format) == srgb) return f;
    logMessage(LogLevel::Warn, std::string("no ") + (srgb ? "sRGB" : "UNORM") +
                                   " swapchain format: the presented colours will differ from obscura-render's");
    return formats[0];
}

Swapchain::Swapchain(VulkanContext& ctx, VkSurfaceKHR surface, VkSurfaceFormatKHR format, PresentModeChoice mode,
                     VkExtent2D wanted, VkSwapchainKHR oldSwapchain)
    : ctx_(ctx), format_(format) {
    VkPhysicalDevice pd = ctx.physicalDevice();
    VkSurfaceCapabilitiesKHR caps;
    VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(pd, surface, &caps));
    // currentExtent is the window's size, or 0xFFFFFFFF when the swapchain decides it.
    if (caps.currentExtent.width != UINT32_MAX) {
        extent_ = caps.currentExtent;
    } else {
        extent_.width = std::clamp(wanted.width, caps.minImageExtent.width, caps.maxImageExtent.width);
        extent_.height = std::clamp(wanted.height, caps.minImageExtent.height, caps.maxImageExtent.height);
    }
    if (extent_.width == 0 || extent_.height == 0) throw DeviceError("Swapchain: the surface has zero size (minimised)");

    uint32_t modeCount = 0;
    VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(pd, surface, &modeCount, nullptr));
    std::vector<VkPresentModeKHR> modes(modeCount);
    VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(pd, surface, &modeCount, modes.data()));
    presentMode_ = VK_PRESENT_MODE_FIFO_KHR; // always supported
    if (std::find(modes.begin(), modes.end(), toVulkan(mode)) != modes.end()) presentMode_ = toVulkan(mode);

    minImageCount_ = std::max(caps.minImageCount + 1, 2u);
    if (caps.maxImageCount > 0) minImageCount_ = std::min(minImageCount_, caps.maxImageCount);
    canReadBack_ = (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT) != 0;
    if (!(caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT))
        throw DeviceError("the window surface does not allow TRANSFER_DST images: cannot copy the render into it");

    VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    info.surface = surface;
    info.minImageCount = minImageCount_;
    info.imageFormat = format.format;
    info.imageColorSpace = format.colorSpace;
    info.imageExtent = extent_;
    info.imageArrayLayers = 1;
    info.imageUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                      (canReadBack_ ? VK_IMAGE_USAGE_TRANSFER_SRC_BIT : 0);
    info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.preTransform = (caps.supportedTransforms & VK_SURFACE_TRANSFORM_IDENTITY_BIT_KHR) ? VK_SURFACE_TRANSFORM_IDENTITY_BIT_KHR
                                                                                           : caps.currentTransform;
    info.compositeAlpha = (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                              ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                              : VkCompositeAlphaFlagBitsKHR(caps.supportedCompositeAlpha & -caps.supportedCompositeAlpha);
    info.presentMode = presentMode_;
    info.clipped = VK_TRUE;
    info.oldSwapchain = oldSwapchain;
    VK_CHECK(vkCreateSwapchainKHR(ctx.device(), &info, nullptr, &swapchain_));

    uint32_t imageCount = 0;
    VK_CHECK(vkGetSwapchainImagesKHR(ctx.device(), swapchain_, &imageCount, nullptr));
    images_.resize(imageCount);
    VK_CHECK(vkGetSwapchainImagesKHR(ctx.device(), swapchain_, &imageCount, images_.data()));
    for (VkImage image : images_)
        views_.push_back(
            createImageView(ctx, image, VK_IMAGE_VIEW_TYPE_2D, format.format, VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1));
}

Swapchain::~Swapchain() {
    views_.clear();
    vkDestroySwapchainKHR(ctx_.device(), swapchain_, nullptr);
}

} // namespace obscura::view
