#pragma once
// How the viewer puts a rendered image on the screen. Two presenters share this interface
// (present_path.cpp picks one): SwapchainPresenter, a VkSwapchainKHR (real GPUs, X servers
// without MIT-SHM), and ShmPresenter, for a software device on an X server with MIT-SHM (the
// pixels reach the server through shared memory instead of the X socket). Both copy the
// renderer's offscreen target into an image of the window's size, run the overlay's render pass
// on it and can keep the presented pixels (screenshots). One frame in flight.
#include <functional>
#include <string>

#include <vulkan/vulkan.h>

#include "image/image_io.h"
#include "vk/handle.h"
#include "vk/resources.h"

namespace obscura::view {

enum class PresentPath { Auto, Swapchain, Shm };
PresentPath presentPathFromString(const std::string& name); // throws InputError
const char* presentPathName(PresentPath path);              // "auto", "swapchain", "shm"

// The last completed frame's presenting. Device times come from timestamps; host times are wall time.
struct PresentTimings {
    double copyMs = 0;       // device: the renderer's target copied (or blitted) into the presented image
    double overlayMs = 0;    // device: the overlay pass
    double readbackMs = 0;   // device, shm: the presented image copied into host memory
    double hostCopyMs = 0;   // shm: that memory copied into the X shared-memory segment
    double serverWaitMs = 0; // shm: waiting until the X server had read the segment's previous frame
    double handOverMs = 0;   // shm: XShmPutImage and the flush; swapchain: vkQueuePresentKHR (on lavapipe it waits
                             // for the device, then sends the pixels through the X socket)
    bool blitted = false;    // formats or sizes differed: vkCmdBlitImage converted or scaled

    PresentTimings& operator+=(const PresentTimings& other);
    PresentTimings dividedBy(double n) const;
};

class Presenter {
public:
    virtual ~Presenter() = default;

    enum class Result {
        Presented,
        PresentedStale, // presented, but the swapchain no longer matches the window: recreate it
        NotPresented,   // the swapchain was out of date before anything was drawn: recreate, retry
    };

    virtual PresentPath path() const = 0;
    // One line for the overlay and --print-fps: the path and its state ("swapchain, present fifo, recreated 1x").
    virtual std::string describe() const = 0;
    // Where the presenting time of `t` went, in this path's terms.
    virtual std::string describeTimings(const PresentTimings& t) const = 0;

    virtual VkExtent2D extent() const = 0;
    virtual VkFormat format() const = 0; // of the presented image: the renderer's target is made so too
    // The overlay draws in this pass (one colour attachment of format(), loaded).
    virtual VkRenderPass overlayPass() const = 0;
    virtual uint32_t minImageCount() const = 0;
    virtual uint32_t imageCount() const = 0;

    // Waits for the device, then makes the presented images at the window's new size.
    virtual void recreate(VkExtent2D wanted) = 0;
    // `source` must be in TRANSFER_SRC_OPTIMAL (the renderer leaves its target so) and stays so.
    // With capture, the presented pixels are kept for takeCapture().
    virtual Result present(const Image& source, const std::function<void(VkCommandBuffer)>& drawOverlay, bool capture) = 0;
    // The pixels of the last captured frame, RGBA (waits for that frame).
    virtual Rgba8Image takeCapture() = 0;
    virtual const PresentTimings& lastTimings() const = 0;
};

// Records the copy of `source` (TRANSFER_SRC_OPTIMAL) into `target` (TRANSFER_DST_OPTIMAL, of
// `format` and `extent`): vkCmdCopyImage where format and size agree, else vkCmdBlitImage
// (NEAREST at the same size converts exactly; a smaller render is filtered up). True: blitted.
bool recordCopyIntoPresented(VkCommandBuffer cmd, VkPhysicalDevice physicalDevice, const Image& source, VkImage target,
                             VkFormat format, VkExtent2D extent);
// The overlay pass: one colour attachment of `format`, loaded, drawn over and stored, in
// COLOR_ATTACHMENT_OPTIMAL before and after (layouts change by barriers outside the pass).
Unique<VkRenderPass> createOverlayPass(VkDevice device, VkFormat format);
// RGBA pixels from 32-bit pixels in memory (B G R A order where bgra), rows of rowBytes.
Rgba8Image capturedPixels(const void* pixels, uint32_t width, uint32_t height, size_t rowBytes, bool bgra);

} // namespace obscura::view
