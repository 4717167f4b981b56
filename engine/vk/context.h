#pragma once
// The Vulkan instance, the chosen physical device, the logical device and its queue.
// Validation messages are routed to the log and counted, so tests can fail on any.
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "vk/descriptor_allocator.h"
#include "vk/handle.h"
#include "vk/memory_allocator.h"

namespace obscura {

struct ContextOptions {
    bool validation = false; // VK_LAYER_KHRONOS_validation
    bool synchronizationValidation = false;
    std::string
        deviceFilter; // substring of the device name; empty: lavapipe alone where installed (context.cpp), else the best device
    bool lavapipeOnly = false;                   // with no deviceFilter: lavapipe even where the machine has a GPU (render tests)
    std::vector<std::string> instanceExtensions; // e.g. what GLFW needs for a surface
    bool swapchain = false;                      // enable VK_KHR_swapchain on the device
};

class VulkanContext {
public:
    explicit VulkanContext(const ContextOptions& options);
    ~VulkanContext();
    VulkanContext(const VulkanContext&) = delete;
    VulkanContext& operator=(const VulkanContext&) = delete;

    VkInstance instance() const { return instance_; }
    VkPhysicalDevice physicalDevice() const { return physicalDevice_; }
    VkDevice device() const { return device_; }
    VkQueue queue() const { return queue_; }
    uint32_t queueFamily() const { return queueFamily_; }
    const VkPhysicalDeviceProperties& properties() const { return properties_; }
    const VkPhysicalDeviceLimits& limits() const { return properties_.limits; }
    std::string deviceName() const { return properties_.deviceName; }
    // "llvmpipe: Mesa 22.3.6 (LLVM 15.0.6), driver version 22.3.6": the driver's name and
    // information (VkPhysicalDeviceDriverProperties) and its version, as --version gives them.
    std::string driverDescription() const;
    bool timestampsSupported() const { return timestampsSupported_; }
    bool validationEnabled() const { return validation_; }

    // Where every buffer and image takes its memory, and every pass its descriptor sets; both
    // live as long as the device.
    MemoryAllocator& memory() { return *memory_; }
    DescriptorAllocator& descriptors() { return *descriptors_; }

    // Device memory bytes the live buffers and images take (for --stats): their sizes, not the
    // blocks they are placed in.
    void noteAllocation(int64_t bytes) {
        allocatedBytes_ += bytes;
        peakBytes_ = std::max<int64_t>(peakBytes_, allocatedBytes_);
    }
    int64_t allocatedBytes() const { return allocatedBytes_; }
    int64_t peakAllocatedBytes() const { return peakBytes_; }

    // Validation warnings and errors seen so far (info and verbose are not counted).
    uint32_t validationMessageCount() const { return validationMessages_.load(); }

    VkSampleCountFlagBits supportedSampleCount(uint32_t requested) const;

    // Names of every physical device, for error messages and --list-devices.
    static std::vector<std::string> listDevices();
    // For --version: "Vulkan device: NAME\nVulkan driver: NAME (INFO), driver version X.Y.Z (RAW),
    // Vulkan X.Y.Z\n" of the device these options would choose (an instance is made, no
    // device), or "Vulkan device: none (why)\n".
    static std::string describeDevice(const ContextOptions& options);
    // The same for the device a program chooses without --device (OBSCURA_DEVICE if set).
    static std::string describeDefaultDevice();

private:
    static VkBool32 VKAPI_PTR onValidationMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                  VkDebugUtilsMessageTypeFlagsEXT types,
                                                  const VkDebugUtilsMessengerCallbackDataEXT* data, void* self);
    void choosePhysicalDevice(const std::string& filter);
    static void pickPhysicalDevice(VkInstance instance, const std::string& filter, VkPhysicalDevice& physicalDevice,
                                   VkPhysicalDeviceProperties& properties);
    void release();

    bool validation_ = false;
    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkPhysicalDevice physicalDevice_ = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties properties_{};
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    uint32_t queueFamily_ = 0;
    bool timestampsSupported_ = false;
    std::atomic<uint32_t> validationMessages_{0};
    int64_t allocatedBytes_ = 0;
    int64_t peakBytes_ = 0;
    std::unique_ptr<MemoryAllocator> memory_;
    std::unique_ptr<DescriptorAllocator> descriptors_;
};

} // namespace obscura
