#pragma once
// The VkSwapchainKHR of the window's surface, its images and their views. Recreated (with
// the old one handed over) whenever the window's size changes or presentation reports it
// out of date.
#include <cstdint>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "vk/context.h"
#include "vk/handle.h"

namespace obscura::view {

enum class PresentModeChoice { Fifo, Mailbox, Immediate };
PresentModeChoice presentModeFromString(const std::string& name); // throws InputError

// Picks the surface format whose encoding matches the offscreen target: an sRGB target goes
// into an sRGB swapchain image, a UNORM one into a UNORM image (copied where the channel order
// matches too, else blitted: decode + encode, exact for 8 bits), so the presented pixels equal
// the offscreen render's bytes.
VkSurfaceFormatKHR chooseSurfaceFormat(VkPhysicalDevice physicalDevice, VkSurfaceKHR surface, bool srgb);
// B8G8R8A8 (sRGB or UNORM): the renderer's target is made so too, and copied as it is.
bool isBgra(VkFormat format);

class Swapchain {
public:
    Swapchain(VulkanContext& ctx, VkSurfaceKHR surface, VkSurfaceFormatKHR format, PresentModeChoice mode, VkExtent2D wanted,
              VkSwapchainKHR oldSwapchain = VK_NULL_HANDLE);
    ~Swapchain();
    Swapchain(const Swapchain&) = delete;
    Swapchain& operator=(const Swapchain&) = delete;

    VkSwapchainKHR handle() const { return swapchain_; }
    VkExtent2D extent() const { return extent_; }
    VkFormat format() const { return format_.format; }
    VkPresentModeKHR presentMode() const { return presentMode_; }
    uint32_t minImageCount() const { return minImageCount_; }
    uint32_t imageCount() const { return uint32_t(images_.size()); }
    VkImage image(uint32_t i) const { return images_[i]; }
    VkImageView view(uint32_t i) const { return views_[i]; }
    // False when the surface does not allow TRANSFER_SRC (screenshots then read the offscreen target).
    bool canReadBack() const { return canReadBack_; }

private:
    VulkanContext& ctx_;
    VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
    VkSurfaceFormatKHR format_{};
    VkPresentModeKHR presentMode_ = VK_PRESENT_MODE_FIFO_KHR;
    VkExtent2D extent_{};
    uint32_t minImageCount_ = 2;
    bool canReadBack_ = false;
    std::vector<VkImage> images_;
    std::vector<Unique<VkImageView>> views_;
};

} // namespace obscura::view
