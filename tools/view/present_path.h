#pragma once
// Picks how the viewer presents (presenter.h). auto: the MIT-SHM path where the device is a
// software one (VK_PHYSICAL_DEVICE_TYPE_CPU: lavapipe, whose swapchain sends the pixels through
// the X socket) and the window's X server offers MIT-SHM; else a swapchain. swapchain or shm
// force one (shm fails with the reason where it cannot work).
#include <memory>
#include <string>

#include "presenter.h"
#include "swapchain.h"
#include "vk/context.h"
#include "window.h"

namespace obscura::view {

struct PresenterChoice {
    std::unique_ptr<Surface> surface; // the swapchain path's; destroy after the presenter
    std::unique_ptr<Presenter> presenter;
    std::string reason; // why this path (for --print-fps and the overlay)
};

PresenterChoice choosePresenter(VulkanContext& ctx, const Window& window, PresentPath path, bool srgb, PresentModeChoice mode,
                                VkExtent2D size);

} // namespace obscura::view
