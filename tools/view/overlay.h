#pragma once
// The on-screen overlay: Dear ImGui (Debian's libimgui-dev, with its GLFW and Vulkan
// backends) drawn in the presenter's overlay pass. It shows the frame time and its split, the
// knobs and (a click opens it) the render plan; H hides it.
#include <string>

#include <vulkan/vulkan.h>

#include "presenter.h"
#include "vk/context.h"
#include "vk/handle.h"

struct GLFWwindow;

namespace obscura {
class CommandRunner;
}

namespace obscura::view {

struct OverlayContent {
    double frameMs = 0, fps = 0;
    double renderMs = 0, presentMs = 0; // the last frame's renderFrame() and overlay + copy + present
    PresentTimings present;             // where the presenting went (the frame before)
    std::string presentSplit;           // the presenter's words for it
    // Inside renderFrame, device time of the last frame: map and table (re)builds, the scene
    // pass, and how many maps were rebuilt (a view-dependent map only when the view turned).
    double mapsMs = 0, sceneMs = 0;
    int mapBuilds = 0;
    std::string device;
    std::string status; // window size, present mode, camera, light
    std::string plan;   // RenderPlan::describe()
    std::string toggles;
    std::string help;
};

class Overlay {
public:
    // Installs ImGui's GLFW callbacks after the viewer's own (ImGui chains to them).
    Overlay(VulkanContext& ctx, CommandRunner& runner, GLFWwindow* window, VkRenderPass pass, uint32_t minImageCount,
            uint32_t imageCount);
    ~Overlay();
    Overlay(const Overlay&) = delete;
    Overlay& operator=(const Overlay&) = delete;

    void setMinImageCount(uint32_t count);
    bool visible() const { return visible_; }
    void setVisible(bool v) { visible_ = v; }
    // True while ImGui wants the mouse / keyboard (dragging its window, say).
    bool wantsMouse() const;
    bool wantsKeyboard() const;

    // Builds this frame's UI; call once per frame before draw().
    void build(const OverlayContent& content);
    // Records the draw commands into the overlay pass.
    void draw(VkCommandBuffer cmd);

private:
    Unique<VkDescriptorPool> pool_;
    bool visible_ = true;
    bool built_ = false;
};

} // namespace obscura::view
