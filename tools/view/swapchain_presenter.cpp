#include "swapchain_presenter.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "util/error.h"
#include "vk/check.h"

namespace obscura::view {
namespace {

// A colour barrier on a swapchain image, through the engine's transitionImage.
void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageLayout from, VkImageLayout to, VkPipelineStageFlags2 srcStage,
                  VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
    transitionImage(cmd, image, {from, to, srcStage, dstStage, srcAccess, dstAccess});
}

const char* presentModeName(VkPresentModeKHR m) {
    switch (m) {
    case VK_PRESENT_MODE_IMMEDIATE_KHR: return "immediate";
    case VK_PRESENT_MODE_MAILBOX_KHR: return "mailbox";
    case VK_PRESENT_MODE_FIFO_KHR: return "fifo";
    case VK_PRESENT_MODE_FIFO_RELAXED_KHR: return "fifo relaxed";
    default: return "other";
    }
}

} // namespace

SwapchainPresenter::SwapchainPresenter(VulkanContext& ctx, VkSurfaceKHR surface, bool srgb, PresentModeChoice mode,
                                       VkExtent2D wanted)
    : ctx_(ctx), surface_(surface), mode_(mode), timer_(ctx, 2) {
    VkDevice device = ctx.device();
    VkBool32 supported = VK_FALSE;
    VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR(ctx.physicalDevice(), ctx.queueFamily(), surface, &supported));
    if (!supported)
        throw DeviceError("device '" + ctx.deviceName() + "' cannot present to this window from queue family " +
                          std::to_string(ctx.queueFamily()));
    format_ = chooseSurfaceFormat(ctx.physicalDevice(), surface, srgb);

    renderPass_ = createOverlayPass(device, format_.format);

    pool_ = createCommandPool(ctx);
    cmd_ = allocateCommandBuffer(ctx, pool_);
    frameDone_ = createFence(ctx);
    imageAcquired_ = createSemaphore(ctx);

    swapchain_ = std::make_unique<Swapchain>(ctx, surface, format_, mode, wanted);
    createFramebuffers();
}

SwapchainPresenter::~SwapchainPresenter() {
    vkDeviceWaitIdle(ctx_.device());
    framebuffers_.clear();
    swapchain_.reset();
}

std::string SwapchainPresenter::describe() const {
    return std::string("swapchain (VkSwapchainKHR, present ") + presentModeName(swapchain_->presentMode()) + ", recreated " +
           std::to_string(recreations_) + "x)";
}

std::string SwapchainPresenter::describeTimings(const PresentTimings& t) const {
    char text[200];
    const char* copy = t.blitted ? "blit" : "copy";
    std::snprintf(text, sizeof(text), "device: %s %.2f ms, overlay %.2f ms; vkQueuePresentKHR %.2f ms", copy, t.copyMs,
                  t.overlayMs, t.handOverMs);
    return text;
}

void SwapchainPresenter::createFramebuffers() {
    VkDevice device = ctx_.device();
    framebuffers_.clear();
    renderDone_.clear();
    for (uint32_t i = 0; i < swapchain_->imageCount(); ++i) {
        VkImageView view = swapchain_->view(i);
        VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
        info.renderPass = renderPass_;
        info.attachmentCount = 1;
        info.pAttachments = &view;
        info.width = swapchain_->extent().width;
        info.height = swapchain_->extent().height;
        info.layers = 1;
        VkFramebuffer fb = VK_NULL_HANDLE;
        VK_CHECK(vkCreateFramebuffer(device, &info, nullptr, &fb));
        framebuffers_.emplace_back(fb, [device](VkFramebuffer f) { vkDestroyFramebuffer(device, f, nullptr); });
        renderDone_.push_back(createSemaphore(ctx_));
    }
}

void SwapchainPresenter::waitForFrame() {
    if (!frameInFlight_) return;
    VkFence fence = frameDone_;
    VK_CHECK(vkWaitForFences(ctx_.device(), 1, &fence, VK_TRUE, UINT64_MAX));
    VK_CHECK(vkResetFences(ctx_.device(), 1, &fence));
    frameInFlight_ = false;
    lastTimings_ = inFlightTimings_;
    lastTimings_.copyMs = std::max(0.0, timer_.ms(0));
    lastTimings_.overlayMs = std::max(0.0, timer_.ms(1));
}

void SwapchainPresenter::recreate(VkExtent2D wanted) {
    waitForFrame();
    VK_CHECK(vkDeviceWaitIdle(ctx_.device()));
    framebuffers_.clear();
    auto next = std::make_unique<Swapchain>(ctx_, surface_, format_, mode_, wanted, swapchain_->handle());
    swapchain_ = std::move(next); // destroys the old one, now retired
    createFramebuffers();
    recreations_++;
}

// The frame copied into the capture buffer for takeCapture: from the presented image where the
// swapchain allows reading it back, else from the renderer's image; the presented image left
// ready to present.
void SwapchainPresenter::recordCapture(const Image& source, VkImage image, VkExtent2D extent) {
    const bool fromSwapchain = swapchain_->canReadBack();
    captureWidth_ = fromSwapchain ? extent.width : source.desc.width;
    captureHeight_ = fromSwapchain ? extent.height : source.desc.height;
    captureBgra_ = isBgra(fromSwapchain ? swapchain_->format() : source.desc.format);
    const VkDeviceSize bytes = VkDeviceSize(captureWidth_) * captureHeight_ * 4;
    if (captureBuffer_.size < bytes)
        captureBuffer_ = createBuffer(ctx_, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::HostVisible);
    VkBufferImageCopy copy{};
    copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    copy.imageExtent = {captureWidth_, captureHeight_, 1};
    if (fromSwapchain) {
        imageBarrier(cmd_, image, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                     VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
        vkCmdCopyImageToBuffer(cmd_, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, captureBuffer_.buffer, 1, &copy);
        imageBarrier(cmd_, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                     VK_PIPELINE_STAGE_2_COPY_BIT, 0, VK_PIPELINE_STAGE_2_NONE, 0);
    } else {
        vkCmdCopyImageToBuffer(cmd_, source.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, captureBuffer_.buffer, 1, &copy);
    }
    memoryBarrier(cmd_, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                  VK_ACCESS_2_HOST_READ_BIT);
    if (!fromSwapchain)
        imageBarrier(cmd_, image, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                     VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_NONE, 0);
}

// The recorded frame submitted: after the acquire, signalling the present's semaphore and the frame fence.
void SwapchainPresenter::submitFrame(uint32_t index) {
    VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    wait.semaphore = imageAcquired_;
    wait.stageMask = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
    VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    signal.semaphore = renderDone_[index];
    signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    VkCommandBufferSubmitInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cmdInfo.commandBuffer = cmd_;
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.waitSemaphoreInfoCount = 1;
    submit.pWaitSemaphoreInfos = &wait;
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &cmdInfo;
    submit.signalSemaphoreInfoCount = 1;
    submit.pSignalSemaphoreInfos = &signal;
    VK_CHECK(vkQueueSubmit2(ctx_.queue(), 1, &submit, frameDone_));
}

Presenter::Result SwapchainPresenter::present(const Image& source, const std::function<void(VkCommandBuffer)>& drawOverlay,
                                              bool capture) {
    waitForFrame();
    VkDevice device = ctx_.device();
    uint32_t index = 0;
    const VkResult acquired =
        vkAcquireNextImageKHR(device, swapchain_->handle(), UINT64_MAX, imageAcquired_, VK_NULL_HANDLE, &index);
    if (acquired == VK_ERROR_OUT_OF_DATE_KHR) return Result::NotPresented;
    if (acquired != VK_SUBOPTIMAL_KHR) VK_CHECK(acquired);
    const VkImage image = swapchain_->image(index);
    const VkExtent2D extent = swapchain_->extent();

    beginOneTimeCommands(cmd_);

    timer_.reset(cmd_);
    timer_.begin(cmd_, 0);
    // The acquire semaphore is waited at the transfer stage; the layout change chains after it.
    imageBarrier(cmd_, image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                 VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, 0, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    inFlightTimings_ = {};
    inFlightTimings_.blitted = recordCopyIntoPresented(cmd_, ctx_.physicalDevice(), source, image, swapchain_->format(), extent);
    imageBarrier(cmd_, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                 VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                 VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                 VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    timer_.end(cmd_, 0);

    timer_.begin(cmd_, 1);
    VkRenderPassBeginInfo pass{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    pass.renderPass = renderPass_;
    pass.framebuffer = framebuffers_[index];
    pass.renderArea = {{0, 0}, extent};
    vkCmdBeginRenderPass(cmd_, &pass, VK_SUBPASS_CONTENTS_INLINE);
    if (drawOverlay) drawOverlay(cmd_);
    vkCmdEndRenderPass(cmd_);
    timer_.end(cmd_, 1);

    captureReady_ = false;
    if (capture)
        recordCapture(source, image, extent);
    else
        imageBarrier(cmd_, image, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                     VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_NONE, 0);
    VK_CHECK(vkEndCommandBuffer(cmd_));
    submitFrame(index);
    frameInFlight_ = true;
    captureReady_ = capture;

    VkSemaphore renderDone = renderDone_[index];
    VkSwapchainKHR swapchain = swapchain_->handle();
    VkPresentInfoKHR presentInfo{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    presentInfo.waitSemaphoreCount = 1;
    presentInfo.pWaitSemaphores = &renderDone;
    presentInfo.swapchainCount = 1;
    presentInfo.pSwapchains = &swapchain;
    presentInfo.pImageIndices = &index;
    const auto presentStart = std::chrono::steady_clock::now();
    const VkResult presented = vkQueuePresentKHR(ctx_.queue(), &presentInfo);
    inFlightTimings_.handOverMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - presentStart).count();
    if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR || acquired == VK_SUBOPTIMAL_KHR)
        return Result::PresentedStale; // drawn and submitted; the window system may have dropped it
    VK_CHECK(presented);
    return Result::Presented;
}

Rgba8Image SwapchainPresenter::takeCapture() {
    if (!captureReady_) throw DeviceError("takeCapture: no frame was captured");
    waitForFrame();
    Rgba8Image out =
        capturedPixels(captureBuffer_.mapped, captureWidth_, captureHeight_, size_t(captureWidth_) * 4, captureBgra_);
    captureReady_ = false;
    return out;
}

} // namespace obscura::view
