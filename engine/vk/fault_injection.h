#pragma once
// The seam where tests make the device fail part-way. Every device-memory allocation, queue
// submit and fence wait of the engine goes through injectedFault(), which counts it (the
// counts are in obscura-render --stats as "vulkan_calls"). In a build with fault injection
// (CMake option OBSCURA_FAULT_INJECTION, on where the tests are built) the variable
// OBSCURA_INJECT_FAULT="allocation:N", "submit:N" or "wait:N" (several joined by commas)
// makes the Nth such call of the process fail: the allocation with
// VK_ERROR_OUT_OF_DEVICE_MEMORY, the submit or the wait with VK_ERROR_DEVICE_LOST. A failing
// wait is reported after the work is done, so nothing in flight is destroyed under the device.
#include <cstdint>

#include <vulkan/vulkan.h>

namespace obscura {

enum class VulkanCall { Allocation, Submit, Wait };

// Counts the call; VK_SUCCESS, or the result the call is to fail with instead of being made.
VkResult injectedFault(VulkanCall call);

struct VulkanCallCounts {
    uint64_t allocations = 0, submits = 0, waits = 0;
};
VulkanCallCounts vulkanCallCounts();

// Whether this build reads OBSCURA_INJECT_FAULT.
bool faultInjectionBuilt();

} // namespace obscura
