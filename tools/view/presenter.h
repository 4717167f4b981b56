#pragma once
// Puts a rendered image on the screen: acquires a swapchain image, copies the renderer's
// offscreen target into it (vkCmdCopyImage where the target has the swapchain's format and
// size, as the viewer makes it; else vkCmdBlitImage converts and scales), runs the overlay's
// render pass on top, presents. One frame in flight: the renderer itself waits for its frame,
// so a second one would buy nothing. Optionally copies the presented image back (screenshots).
// Times its part of the frame (PresentTimings) for the overlay's split.
#include <functional>
#include <memory>
#include <vector>

#include <vulkan/vulkan.h>

#include "image/image_io.h"
#include "swapchain.h"
#include "vk/commands.h"
#include "vk/context.h"
#include "vk/handle.h"
#include "vk/resources.h"

namespace obscura::view {

// The last completed frame's presenting: device time of the copy (or blit) into the swapchain
// image and of the overlay pass (timestamps), and the wall time of vkQueuePresentKHR, which
// on lavapipe waits for both and hands the pixels to the window system (Xvfb copies them).
struct PresentTimings {
    double copyMs = 0, overlayMs = 0, presentCallMs = 0;
    bool blitted = false; // formats or sizes differed: vkCmdBlitImage converted or scaled
};

class Presenter {
public:
    Presenter(VulkanContext& ctx, VkSurfaceKHR surface, bool srgb, PresentModeChoice mode, VkExtent2D wanted);
    ~Presenter();
    Presenter(const Presenter&) = delete;
    Presenter& operator=(const Presenter&) = delete;

    const Swapchain& swapchain() const { return *swapchain_; }
    VkExtent2D extent() const { return swapchain_->extent(); }
    // The overlay draws in this pass (one colour attachment: the swapchain image, loaded).
    VkRenderPass overlayPass() const { return renderPass_; }
    uint32_t recreations() const { return recreations_; }

    // Waits for the device, then replaces the swapchain (the old one is handed over).
    void recreate(VkExtent2D wanted);

    enum class Result {
        Presented,
        PresentedStale, // presented, but the swapchain no longer matches the window: recreate it
        NotPresented,   // the swapchain was out of date before anything was drawn: recreate, retry
    };
    // `source` must be in TRANSFER_SRC_OPTIMAL (the renderer leaves its target so) and stays so.
    // With capture, the presented pixels are kept for takeCapture().
    Result present(const Image& source, const std::function<void(VkCommandBuffer)>& drawOverlay, bool capture);
    // The pixels of the last captured frame, RGBA (waits for that frame).
    Rgba8Image takeCapture();
    // The last frame whose commands completed (the one before the frame just presented, or
    // that one after takeCapture).
    const PresentTimings& lastTimings() const { return lastTimings_; }

private:
    void createFramebuffers();
    void waitForFrame();

    VulkanContext& ctx_;
    VkSurfaceKHR surface_;
    VkSurfaceFormatKHR format_{};
    PresentModeChoice mode_;
    std::unique_ptr<Swapchain> swapchain_;
    Unique<VkRenderPass> renderPass_;
    std::vector<Unique<VkFramebuffer>> framebuffers_;
    std::vector<Unique<VkSemaphore>> renderDone_; // one per swapchain image
    Unique<VkSemaphore> imageAcquired_;
    Unique<VkCommandPool> pool_;
    VkCommandBuffer cmd_ = VK_NULL_HANDLE;
    Unique<VkFence> frameDone_;
    bool frameInFlight_ = false;
    uint32_t recreations_ = 0;
    GpuTimer timer_; // intervals: 0 the copy or blit, 1 the overlay pass
    PresentTimings inFlightTimings_, lastTimings_;

    Buffer captureBuffer_;
    uint32_t captureWidth_ = 0, captureHeight_ = 0;
    bool captureBgra_ = false, captureReady_ = false;
};

} // namespace obscura::view
