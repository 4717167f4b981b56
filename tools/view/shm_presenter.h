#pragma once
// The MIT-SHM path (presenter.h), for a software device (lavapipe) under an X server that
// offers MIT-SHM: there the swapchain's software WSI sends every frame through the X socket
// (xcb_put_image). Here: the renderer's target is copied into an image of the window's size,
// the overlay pass draws on it, vkCmdCopyImageToBuffer reads it into mapped memory, that is
// copied into one of two X shared-memory segments and XShmPutImage hands the segment to the
// server. The segment is rewritten only after the server's completion event for its last put,
// so the server reads one segment while the next frame fills the other.
#include <array>
#include <memory>

#include "presenter.h"
#include "vk/commands.h"
#include "vk/context.h"
#include "x_shm_window.h"

struct GLFWwindow;

namespace obscura::view {

class ShmPresenter final : public Presenter {
public:
    // Throws DeviceError (naming what is missing) where the window's X server cannot do it.
    ShmPresenter(VulkanContext& ctx, GLFWwindow* window, bool srgb, VkExtent2D size);
    ~ShmPresenter() override;
    ShmPresenter(const ShmPresenter&) = delete;
    ShmPresenter& operator=(const ShmPresenter&) = delete;

    PresentPath path() const override { return PresentPath::Shm; }
    std::string describe() const override;
    std::string describeTimings(const PresentTimings& t) const override;
    VkExtent2D extent() const override { return extent_; }
    VkFormat format() const override { return format_; }
    VkRenderPass overlayPass() const override { return renderPass_; }
    uint32_t minImageCount() const override { return 2; }
    uint32_t imageCount() const override { return 2; }

    void recreate(VkExtent2D size) override;
    // Waits for its commands (the pixels must be in host memory for the server), so it always
    // returns Presented and lastTimings() is this frame's.
    Result present(const Image& source, const std::function<void(VkCommandBuffer)>& drawOverlay, bool capture) override;
    Rgba8Image takeCapture() override;
    const PresentTimings& lastTimings() const override { return lastTimings_; }

private:
    void createTargets(VkExtent2D size);

    VulkanContext& ctx_;
    XShmWindow x_;
    VkFormat format_;
    VkExtent2D extent_{};
    Unique<VkRenderPass> renderPass_;
    Image image_; // the presented image: the target copied in, the overlay drawn on it
    Unique<VkFramebuffer> framebuffer_;
    Buffer readback_; // host-visible, mapped: the presented image's pixels, rows of extent_.width * 4 bytes
    std::array<std::unique_ptr<XShmWindow::Segment>, 2> segments_;
    uint32_t nextSegment_ = 0;
    const XShmWindow::Segment* lastPut_ = nullptr;
    Unique<VkCommandPool> pool_;
    VkCommandBuffer cmd_ = VK_NULL_HANDLE;
    Unique<VkFence> frameDone_;
    GpuTimer timer_; // intervals: 0 the copy or blit, 1 the overlay pass, 2 the readback
    PresentTimings lastTimings_;
    uint32_t recreations_ = 0;
    bool captureReady_ = false;
};

} // namespace obscura::view
