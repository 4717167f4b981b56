#include "shm_presenter.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>

#include "util/error.h"
#include "vk/check.h"

namespace obscura::view {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point start) { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); }

} // namespace

ShmPresenter::ShmPresenter(VulkanContext& ctx, GLFWwindow* window, bool srgb, VkExtent2D size)
    : ctx_(ctx), x_(window), format_(srgb ? VK_FORMAT_B8G8R8A8_SRGB : VK_FORMAT_B8G8R8A8_UNORM), timer_(ctx, 3) {
    renderPass_ = createOverlayPass(ctx.device(), format_);
    pool_ = createCommandPool(ctx);
    cmd_ = allocateCommandBuffer(ctx, pool_);
    frameDone_ = createFence(ctx);
    createTargets(size);
}

ShmPresenter::~ShmPresenter() { vkDeviceWaitIdle(ctx_.device()); }

void ShmPresenter::createTargets(VkExtent2D size) {
    extent_ = {std::max(size.width, 1u), std::max(size.height, 1u)};
    framebuffer_ = {};
    ImageDesc desc;
    desc.width = extent_.width;
    desc.height = extent_.height;
    desc.format = format_;
    desc.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    image_ = createImage(ctx_, desc);
    VkImageView view = image_.view;
    VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    info.renderPass = renderPass_;
    info.attachmentCount = 1;
    info.pAttachments = &view;
    info.width = extent_.width;
    info.height = extent_.height;
    info.layers = 1;
    VkDevice device = ctx_.device();
    VkFramebuffer fb = VK_NULL_HANDLE;
    VK_CHECK(vkCreateFramebuffer(device, &info, nullptr, &fb));
    framebuffer_ = Unique<VkFramebuffer>(fb, [device](VkFramebuffer f) { vkDestroyFramebuffer(device, f, nullptr); });
    readback_ = createBuffer(ctx_, VkDeviceSize(extent_.width) * extent_.height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                             MemoryUse::HostVisible);
    for (auto& segment : segments_) {
        segment.reset(); // waits until the server has read it
        segment = x_.createSegment(extent_.width, extent_.height);
    }
    nextSegment_ = 0;
    lastPut_ = nullptr;
    captureReady_ = false;
}

void ShmPresenter::recreate(VkExtent2D size) {
    VK_CHECK(vkDeviceWaitIdle(ctx_.device()));
    createTargets(size);
    recreations_++;
}

std::string ShmPresenter::describe() const {
    return "shm (MIT-SHM XShmPutImage, 2 segments, recreated " + std::to_string(recreations_) + "x)";
}

std::string ShmPresenter::describeTimings(const PresentTimings& t) const {
    char text[300];
    std::snprintf(text, sizeof(text),
                  "device: %s %.2f ms, overlay %.2f ms, readback %.2f ms; host: memcpy %.2f ms, X server wait %.2f ms, "
                  "XShmPutImage %.2f ms",
                  t.blitted ? "blit" : "copy", t.copyMs, t.overlayMs, t.readbackMs, t.hostCopyMs, t.serverWaitMs, t.handOverMs);
    return text;
}

Presenter::Result ShmPresenter::present(const Image& source, const std::function<void(VkCommandBuffer)>& drawOverlay,
                                        bool capture) {
    PresentTimings t;
    beginOneTimeCommands(cmd_);
    timer_.reset(cmd_);

    timer_.begin(cmd_, 0);
    // The last frame's readback is complete (its fence was waited): the old contents are discarded.
    transitionImage(cmd_, image_,
                    {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                     VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, 0, VK_ACCESS_2_TRANSFER_WRITE_BIT});
    t.blitted = recordCopyIntoPresented(cmd_, ctx_.physicalDevice(), source, image_.image, format_, extent_);
    transitionImage(cmd_, image_,
                    {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                     VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                     VK_ACCESS_2_TRANSFER_WRITE_BIT,
                     VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT});
    timer_.end(cmd_, 0);

    timer_.begin(cmd_, 1);
    VkRenderPassBeginInfo pass{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    pass.renderPass = renderPass_;
    pass.framebuffer = framebuffer_;
    pass.renderArea = {{0, 0}, extent_};
    vkCmdBeginRenderPass(cmd_, &pass, VK_SUBPASS_CONTENTS_INLINE);
    if (drawOverlay) drawOverlay(cmd_);
    vkCmdEndRenderPass(cmd_);
    timer_.end(cmd_, 1);

    timer_.begin(cmd_, 2);
    transitionImage(cmd_, image_,
                    {VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                     VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                     VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_ACCESS_2_TRANSFER_READ_BIT});
    VkBufferImageCopy copy{};
    copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    copy.imageExtent = {extent_.width, extent_.height, 1};
    vkCmdCopyImageToBuffer(cmd_, image_.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback_.buffer, 1, &copy);
    memoryBarrier(cmd_, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                  VK_ACCESS_2_HOST_READ_BIT);
    timer_.end(cmd_, 2);
    VK_CHECK(vkEndCommandBuffer(cmd_));

    VkCommandBufferSubmitInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cmdInfo.commandBuffer = cmd_;
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &cmdInfo;
    VkFence fence = frameDone_;
    VK_CHECK(vkQueueSubmit2(ctx_.queue(), 1, &submit, fence));

    // While the device works: the segment to fill must have been read by the server.
    XShmWindow::Segment& segment = *segments_[nextSegment_];
    const auto waitStart = Clock::now();
    x_.waitUntilRead(segment);
    t.serverWaitMs = msSince(waitStart);
    VK_CHECK(vkWaitForFences(ctx_.device(), 1, &fence, VK_TRUE, UINT64_MAX));
    VK_CHECK(vkResetFences(ctx_.device(), 1, &fence));
    t.copyMs = std::max(0.0, timer_.ms(0));
    t.overlayMs = std::max(0.0, timer_.ms(1));
    t.readbackMs = std::max(0.0, timer_.ms(2));

    const auto copyStart = Clock::now();
    const size_t rowBytes = size_t(extent_.width) * 4;
    const auto* from = static_cast<const uint8_t*>(readback_.mapped);
    if (segment.rowBytes() == rowBytes)
        std::memcpy(segment.pixels(), from, rowBytes * extent_.height);
    else
        for (uint32_t y = 0; y < extent_.height; ++y)
            std::memcpy(segment.pixels() + y * segment.rowBytes(), from + y * rowBytes, rowBytes);
    t.hostCopyMs = msSince(copyStart);

    const auto putStart = Clock::now();
    x_.put(segment);
    t.handOverMs = msSince(putStart);
    lastPut_ = &segment;
    nextSegment_ = (nextSegment_ + 1) % uint32_t(segments_.size());
    lastTimings_ = t;
    captureReady_ = capture;
    return Result::Presented;
}

Rgba8Image ShmPresenter::takeCapture() {
    if (!captureReady_) throw DeviceError("takeCapture: no frame was captured");
    captureReady_ = false;
    // The bytes the X server was given: the segment put last (rewritten two frames later at the earliest).
    return capturedPixels(lastPut_->pixels(), lastPut_->width(), lastPut_->height(), lastPut_->rowBytes(), true);
}

} // namespace obscura::view
