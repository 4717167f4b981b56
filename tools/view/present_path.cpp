#include "present_path.h"

#include "shm_presenter.h"
#include "swapchain_presenter.h"
#include "util/error.h"

namespace obscura::view {

PresenterChoice choosePresenter(VulkanContext& ctx, const Window& window, PresentPath path, bool srgb, PresentModeChoice mode,
                                VkExtent2D size) {
    PresenterChoice c;
    const bool software = ctx.properties().deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
    if (path == PresentPath::Shm) {
        c.presenter = std::make_unique<ShmPresenter>(ctx, window.handle(), srgb, size); // throws with the reason
        c.reason = "--present-path shm";
    } else if (path == PresentPath::Auto && software) {
        try {
            c.presenter = std::make_unique<ShmPresenter>(ctx, window.handle(), srgb, size);
            c.reason = "software device, X server with MIT-SHM";
        } catch (const DeviceError& e) {
            c.reason = std::string("software device, but no MIT-SHM: ") + e.what();
        }
    } else {
        c.reason = path == PresentPath::Swapchain ? "--present-path swapchain" : "hardware device";
    }
    if (!c.presenter) {
        c.surface = std::make_unique<Surface>(ctx.instance(), window);
        c.presenter = std::make_unique<SwapchainPresenter>(ctx, c.surface->get(), srgb, mode, size);
    }
    return c;
}

} // namespace obscura::view
