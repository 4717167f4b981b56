#pragma once
// VK_CHECK throws a DeviceError naming the call, its VkResult and where it was made,
// in every build type (an assert-only check would let release builds fail silently).
#include <string>
#include <vulkan/vk_enum_string_helper.h>
#include <vulkan/vulkan.h>

#include "util/error.h"

namespace obscura {

[[noreturn]] inline void throwVulkanError(const char* call, VkResult result, const char* file, int line) {
    std::string what = std::string(call) + " failed with " + string_VkResult(result) + " at " + file + ":" + std::to_string(line);
    if (result == VK_ERROR_OUT_OF_DEVICE_MEMORY || result == VK_ERROR_OUT_OF_HOST_MEMORY)
        what += " (out of memory: try a smaller output or map size)";
    if (result == VK_ERROR_DEVICE_LOST) what += " (device lost)";
    throw DeviceError(what);
}

} // namespace obscura

#define VK_CHECK(call)                                                                                                           \
    do {                                                                                                                         \
        VkResult obscuraResult_ = (call);                                                                                        \
        if (obscuraResult_ != VK_SUCCESS) ::obscura::throwVulkanError(#call, obscuraResult_, __FILE__, __LINE__);                \
    } while (0)
