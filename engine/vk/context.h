#pragma once
// The Vulkan instance, the chosen physical device, the logical device and its queue.
// Validation messages are routed to the log and counted, so tests can fail on any.
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "vk/handle.h"

namespace obscura {

struct ContextOptions {
    bool validation = false; // VK_LAYER_KHRONOS_validation
    bool synchronizationValidation = false;
    std::string
        deviceFilter; // substring of the device name; empty: lavapipe alone where installed (context.cpp), else the best device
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
    bool timestampsSupported() const { return timestampsSupported_; }
    bool validationEnabled() const { return validation_; }

    // Device memory bytes currently allocated through this context (for --stats).
    void noteAllocation(int64_t bytes) {
        allocatedBytes_ += bytes;
        peakBytes_ = std::max<int64_t>(peakBytes_, allocatedBytes_);
    }
    int64_t allocatedBytes() const { return allocatedBytes_; }
    int64_t peakAllocatedBytes() const { return peakBytes_; }

    // Validation warnings and errors seen so far (info and verbose are not counted).
    uint32_t validationMessageCount() const { return validationMessages_.load(); }

    uint32_t findMemoryType(uint32_t typeBits, VkMemoryPropertyFlags wanted) const;
    VkMemoryPropertyFlags memoryTypeFlags(uint32_t typeIndex) const {
        return memoryProperties_.memoryTypes[typeIndex].propertyFlags;
    }
    VkSampleCountFlagBits supportedSampleCount(uint32_t requested) const;

    // Names of every physical device, for error messages and --list-devices.
    static std::vector<std::string> listDevices();

private:
    static VkBool32 VKAPI_PTR onValidationMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                  VkDebugUtilsMessageTypeFlagsEXT types,
                                                  const VkDebugUtilsMessengerCallbackDataEXT* data, void* self);
    void choosePhysicalDevice(const std::string& filter);
    void release();

    bool validation_ = false;
    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkPhysicalDevice physicalDevice_ = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties properties_{};
    VkPhysicalDeviceMemoryProperties memoryProperties_{};
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    uint32_t queueFamily_ = 0;
    bool timestampsSupported_ = false;
    std::atomic<uint32_t> validationMessages_{0};
    int64_t allocatedBytes_ = 0;
    int64_t peakBytes_ = 0;
};

} // namespace obscura
