#include "window.h"

#include <chrono>
#include <thread>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include "util/error.h"
#include "util/log.h"
#include "vk/check.h"

namespace obscura::view {
namespace {

std::string lastGlfwError() {
    const char* description = nullptr;
    const int code = glfwGetError(&description);
    if (code == GLFW_NO_ERROR) return "no GLFW error reported";
    return description ? description : ("GLFW error " + std::to_string(code));
}

} // namespace

GlfwLibrary::GlfwLibrary() {
    glfwSetErrorCallback([](int code, const char* description) {
        logMessage(LogLevel::Warn, "GLFW error " + std::to_string(code) + ": " + (description ? description : ""));
    });
    if (!glfwInit()) throw DeviceError("glfwInit failed (" + lastGlfwError() + "); is DISPLAY set to a running X server?");
    if (!glfwVulkanSupported()) {
        glfwTerminate();
        throw DeviceError("GLFW found no Vulkan loader (libvulkan.so.1)");
    }
}

GlfwLibrary::~GlfwLibrary() { glfwTerminate(); }

std::vector<std::string> GlfwLibrary::requiredInstanceExtensions() const {
    uint32_t count = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&count);
    if (!names) throw DeviceError("glfwGetRequiredInstanceExtensions: no surface extensions (" + lastGlfwError() + ")");
    return std::vector<std::string>(names, names + count);
}

Window::Window(int width, int height, const std::string& title) {
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (!window_)
        throw DeviceError("glfwCreateWindow " + std::to_string(width) + "x" + std::to_string(height) +
                          " failed: " + lastGlfwError());
}

Window::~Window() { glfwDestroyWindow(window_); }

bool Window::shouldClose() const { return glfwWindowShouldClose(window_); }
void Window::requestClose() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
void Window::setTitle(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }
void Window::framebufferSize(int& width, int& height) const { glfwGetFramebufferSize(window_, &width, &height); }

void Window::resize(int width, int height) {
    glfwSetWindowSize(window_, width, height);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(1);
    while (std::chrono::steady_clock::now() < deadline) {
        glfwPollEvents();
        int w = 0, h = 0;
        framebufferSize(w, h);
        if (w == width && h == height) return;
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    logMessage(LogLevel::Warn,
               "the window system did not resize the window to " + std::to_string(width) + "x" + std::to_string(height));
}

VkSurfaceKHR Window::createSurface(VkInstance instance) const {
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    VK_CHECK(glfwCreateWindowSurface(instance, window_, nullptr, &surface));
    return surface;
}

Surface::Surface(VkInstance instance, const Window& window) : instance_(instance), surface_(window.createSurface(instance)) {}
Surface::~Surface() { vkDestroySurfaceKHR(instance_, surface_, nullptr); }

} // namespace obscura::view
