#pragma once
// The GLFW window (no client API: Vulkan presents into it) and its VkSurfaceKHR.
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

struct GLFWwindow;

namespace obscura::view {

// glfwInit / glfwTerminate for the life of the program; throws DeviceError when there is no
// display (DISPLAY unset, no X server) or GLFW finds no Vulkan loader.
class GlfwLibrary {
public:
    GlfwLibrary();
    ~GlfwLibrary();
    GlfwLibrary(const GlfwLibrary&) = delete;
    GlfwLibrary& operator=(const GlfwLibrary&) = delete;
    // The instance extensions a surface needs (VK_KHR_surface + the platform's).
    std::vector<std::string> requiredInstanceExtensions() const;
};

class Window {
public:
    Window(int width, int height, const std::string& title);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    GLFWwindow* handle() const { return window_; }
    bool shouldClose() const;
    void requestClose();
    void setTitle(const std::string& title);
    // Framebuffer size in pixels (0 x 0 while minimised).
    void framebufferSize(int& width, int& height) const;
    // Asks the window system for a new size and processes events until the framebuffer
    // has it (or a second passed: a window manager may refuse).
    void resize(int width, int height);

    VkSurfaceKHR createSurface(VkInstance instance) const;

private:
    GLFWwindow* window_ = nullptr;
};

// Owns a surface; destroyed before the instance.
class Surface {
public:
    Surface(VkInstance instance, const Window& window);
    ~Surface();
    Surface(const Surface&) = delete;
    Surface& operator=(const Surface&) = delete;
    VkSurfaceKHR get() const { return surface_; }

private:
    VkInstance instance_;
    VkSurfaceKHR surface_ = VK_NULL_HANDLE;
};

} // namespace obscura::view
