#include "vk/fault_injection.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <string>

namespace obscura {

namespace {

std::atomic<uint64_t> counts[3];

#ifdef OBSCURA_FAULT_INJECTION
// The call number (1-based) at which each kind fails; 0: never.
struct FaultPlan {
    uint64_t at[3] = {0, 0, 0};
};

FaultPlan readPlan() {
    FaultPlan plan;
    const char* text = std::getenv("OBSCURA_INJECT_FAULT");
    if (!text) return plan;
    const std::string spec = text;
    size_t start = 0;
    while (start < spec.size()) {
        const size_t end = std::min(spec.find(',', start), spec.size());
        const std::string item = spec.substr(start, end - start);
        const size_t colon = item.find(':');
        if (colon != std::string::npos) {
            const std::string kind = item.substr(0, colon);
            const uint64_t n = std::strtoull(item.c_str() + colon + 1, nullptr, 10);
            if (kind == "allocation") plan.at[int(VulkanCall::Allocation)] = n;
            if (kind == "submit") plan.at[int(VulkanCall::Submit)] = n;
            if (kind == "wait") plan.at[int(VulkanCall::Wait)] = n;
        }
        start = end + 1;
    }
    return plan;
}
#endif

} // namespace

VkResult injectedFault(VulkanCall call) {
    const uint64_t n = ++counts[int(call)];
#ifdef OBSCURA_FAULT_INJECTION
    static const FaultPlan plan = readPlan();
    if (plan.at[int(call)] == n) return call == VulkanCall::Allocation ? VK_ERROR_OUT_OF_DEVICE_MEMORY : VK_ERROR_DEVICE_LOST;
#else
    (void)n;
#endif
    return VK_SUCCESS;
}

VulkanCallCounts vulkanCallCounts() {
    VulkanCallCounts c;
    c.allocations = counts[int(VulkanCall::Allocation)].load();
    c.submits = counts[int(VulkanCall::Submit)].load();
    c.waits = counts[int(VulkanCall::Wait)].load();
    return c;
}

bool faultInjectionBuilt() {
#ifdef OBSCURA_FAULT_INJECTION
    return true;
#else
    return false;
#endif
}

} // namespace obscura
