#pragma once
// The swapchain path (presenter.h): acquires a swapchain image, copies the renderer's
// offscreen target into it (vkCmdCopyImage where the target has the swapchain's format and
// size, as the viewer makes it; else vkCmdBlitImage converts and scales), runs the overlay's
// render pass on top, presents. One frame in flight: the renderer itself waits for its frame,
// so a second one would buy nothing.
#include <memory>
#include <vector>

#include <vulkan/vulkan.h>

#include "presenter.h"
#include "swapchain.h"
#include "vk/commands.h"
#include "vk/context.h"

namespace obscura::view {

class SwapchainPresenter final : public Presenter {
public:
    SwapchainPresenter(VulkanContext& ctx, VkSurfaceKHR surface, bool srgb, PresentModeChoice mode, VkExtent2D wanted);
    ~SwapchainPresenter() override;
    SwapchainPresenter(const SwapchainPresenter&) = delete;
    SwapchainPresenter& operator=(const SwapchainPresenter&) = delete;

    PresentPath path() const override { return PresentPath::Swapchain; }
    std::string describe() const override;
    std::string describeTimings(const PresentTimings& t) const override;
    VkExtent2D extent() const override { return swapchain_->extent(); }
    VkFormat format() const override { return swapchain_->format(); }
    VkRenderPass overlayPass() const override { return renderPass_; }
    uint32_t minImageCount() const override { return swapchain_->minImageCount(); }
    uint32_t imageCount() const override { return swapchain_->imageCount(); }

    // Waits for the device, then replaces the swapchain (the old one is handed over).
    void recreate(VkExtent2D wanted) override;
    Result present(const Image& source, const std::function<void(VkCommandBuffer)>& drawOverlay, bool capture) override;
    Rgba8Image takeCapture() override;
    // The last frame whose commands completed (the one before the frame just presented, or
    // that one after takeCapture).
    const PresentTimings& lastTimings() const override { return lastTimings_; }

private:
    void createFramebuffers();
    void waitForFrame();
    void recordCapture(const Image& source, VkImage image, VkExtent2D extent);
    void submitFrame(uint32_t index);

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
