#include "vk/context.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "util/log.h"
#include "vk/check.h"

namespace obscura {
namespace {

const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

bool hasLayer(const char* name) {
    uint32_t count = 0;
    vkEnumerateInstanceLayerProperties(&count, nullptr);
    std::vector<VkLayerProperties> layers(count);
    vkEnumerateInstanceLayerProperties(&count, layers.data());
    return std::any_of(layers.begin(), layers.end(),
                       [&](const VkLayerProperties& l) { return std::strcmp(l.layerName, name) == 0; });
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

int deviceTypeRank(VkPhysicalDeviceType type) {
    switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 0;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 1;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 3;
    default: return 4;
    }
}

// lavapipe's driver manifest where the loader looks for drivers, if installed.
std::optional<std::string> lavapipeManifest() {
    for (const char* dir : {"/etc/vulkan/icd.d", "/usr/local/share/vulkan/icd.d", "/usr/share/vulkan/icd.d"}) {
        std::error_code ec;
        for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
            const std::string name = entry.path().filename().string();
            if (name.rfind("lvp_icd", 0) == 0 && entry.path().extension() == ".json") return entry.path().string();
        }
    }
    return std::nullopt;
}

// A GPU's device node: a DRM render node (Intel, AMD, Nouveau, ...), NVIDIA's proprietary
// driver, or WSL's GPU paravirtualisation. Where one exists the loader is given every driver,
// so that a real GPU is used when one is there.
bool gpuDeviceNodePresent() {
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator("/dev/dri", ec))
        if (entry.path().filename().string().rfind("renderD", 0) == 0) return true;
    for (const char* node : {"/dev/nvidiactl", "/dev/nvidia0", "/dev/dxg"})
        if (std::filesystem::exists(node, ec)) return true;
    return false;
}

// The loader opens every installed driver at vkCreateInstance, each GPU driver with the
// libraries it links (on the 2-core VM: Intel, Intel hasvk and radeon besides lavapipe, about
// 20 ms of CPU and 6 MB of resident memory in a process that uses none of them). On a machine
// without a GPU device node (or with one, when ContextOptions::lavapipeOnly asks for lavapipe), with no device asked
// for by name, only lavapipe's manifest is offered to the loader (VK_DRIVER_FILES,
// with Mesa's device-select layer off: one driver leaves nothing to select), for the creation
// of the instance alone; the variables are restored after it. A device asked for by name
// (ContextOptions::deviceFilter: obscura-render --device, OBSCURA_DEVICE) or a driver choice
// of the user's own (VK_ICD_FILENAMES, VK_DRIVER_FILES, VK_ADD_DRIVER_FILES) sees every driver.
class LavapipeOnlyForInstanceCreation {
public:
    explicit LavapipeOnlyForInstanceCreation(const ContextOptions& options) {
        if (!options.deviceFilter.empty() || (gpuDeviceNodePresent() && !options.lavapipeOnly)) return;
        for (const char* v : {"VK_ICD_FILENAMES", "VK_DRIVER_FILES", "VK_ADD_DRIVER_FILES"})
            if (std::getenv(v)) return;
        const std::optional<std::string> manifest = lavapipeManifest();
        if (!manifest) return;
        set("VK_DRIVER_FILES", *manifest);
        set("NODEVICE_SELECT", "1");
    }
    ~LavapipeOnlyForInstanceCreation() {
        for (const auto& [name, previous] : saved_)
            if (previous)
                setenv(name.c_str(), previous->c_str(), 1);
            else
                unsetenv(name.c_str());
    }
    LavapipeOnlyForInstanceCreation(const LavapipeOnlyForInstanceCreation&) = delete;
    LavapipeOnlyForInstanceCreation& operator=(const LavapipeOnlyForInstanceCreation&) = delete;

private:
    void set(const char* name, const std::string& value) {
        const char* previous = std::getenv(name);
        saved_.push_back({name, previous ? std::optional<std::string>(previous) : std::nullopt});
        setenv(name, value.c_str(), 1);
    }
    std::vector<std::pair<std::string, std::optional<std::string>>> saved_;
};

VkInstance createInstance(const ContextOptions& options, bool validation) {
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "obscura";
    app.apiVersion = VK_API_VERSION_1_3;

    std::vector<const char*> extensions;
    for (const auto& e : options.instanceExtensions) extensions.push_back(e.c_str());
    if (validation) extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    std::vector<const char*> layers;
    if (validation) layers.push_back(kValidationLayer);

    VkValidationFeatureEnableEXT syncValidation = VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT;
    VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
    features.enabledValidationFeatureCount = 1;
    features.pEnabledValidationFeatures = &syncValidation;

    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pApplicationInfo = &app;
    info.enabledExtensionCount = uint32_t(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    info.enabledLayerCount = uint32_t(layers.size());
    info.ppEnabledLayerNames = layers.data();
    if (validation && options.synchronizationValidation) info.pNext = &features;

    VkInstance instance = VK_NULL_HANDLE;
    const LavapipeOnlyForInstanceCreation driverChoice(options);
    const VkResult result = vkCreateInstance(&info, nullptr, &instance);
    if (result == VK_ERROR_INCOMPATIBLE_DRIVER || result == VK_ERROR_INITIALIZATION_FAILED) {
        const char* icd = std::getenv("VK_ICD_FILENAMES") ? std::getenv("VK_ICD_FILENAMES") : std::getenv("VK_DRIVER_FILES");
        throw DeviceError(
            std::string("no Vulkan driver could be loaded: vkCreateInstance failed with ") + string_VkResult(result) +
            (icd ? std::string(" (VK_ICD_FILENAMES/VK_DRIVER_FILES name '") + icd + "': is that an installed driver's manifest?)"
                 : std::string(" (install a Vulkan driver: mesa-vulkan-drivers gives lavapipe)")));
    }
    if (result != VK_SUCCESS) throwVulkanError("vkCreateInstance", result, __FILE__, __LINE__);
    return instance;
}

std::string versionString(uint32_t version) {
    return std::to_string(VK_API_VERSION_MAJOR(version)) + "." + std::to_string(VK_API_VERSION_MINOR(version)) + "." +
           std::to_string(VK_API_VERSION_PATCH(version));
}

} // namespace

VulkanContext::VulkanContext(const ContextOptions& options) {
    validation_ = options.validation;
    if (validation_ && !hasLayer(kValidationLayer))
        throw DeviceError("validation was requested but VK_LAYER_KHRONOS_validation is not installed "
                          "(Debian package vulkan-validationlayers)");
    instance_ = createInstance(options, validation_);

    try {
        if (validation_) {
            VkDebugUtilsMessengerCreateInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
            info.messageSeverity =
                VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
            info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
            info.pfnUserCallback = &VulkanContext::onValidationMessage;
            info.pUserData = this;
            auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
                vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
            if (!create) throw DeviceError("vkCreateDebugUtilsMessengerEXT is not available");
            VK_CHECK(create(instance_, &info, nullptr, &messenger_));
        }

        // lavapipeOnly where the loader saw every driver (the user's choice, no manifest found): by name.
        choosePhysicalDevice(options.lavapipeOnly && options.deviceFilter.empty() ? "llvmpipe" : options.deviceFilter);

        uint32_t familyCount = 0;
        vkGetPhysicalDeviceQueueFamilyProperties(physicalDevice_, &familyCount, nullptr);
        std::vector<VkQueueFamilyProperties> families(familyCount);
        vkGetPhysicalDeviceQueueFamilyProperties(physicalDevice_, &familyCount, families.data());
        bool found = false;
        for (uint32_t i = 0; i < familyCount; ++i) {
            const VkQueueFlags need = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
            if ((families[i].queueFlags & need) == need) {
                queueFamily_ = i;
                timestampsSupported_ = families[i].timestampValidBits > 0 && properties_.limits.timestampComputeAndGraphics;
                found = true;
                break;
            }
        }
        if (!found)
            throw DeviceError(std::string("device '") + properties_.deviceName +
                              "' has no queue family with graphics and compute");

        float priority = 1.0f;
        VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
        queueInfo.queueFamilyIndex = queueFamily_;
        queueInfo.queueCount = 1;
        queueInfo.pQueuePriorities = &priority;

        VkPhysicalDeviceFeatures supported{};
        vkGetPhysicalDeviceFeatures(physicalDevice_, &supported);
        VkPhysicalDeviceVulkan13Features features13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
        features13.dynamicRendering = VK_TRUE;
        features13.synchronization2 = VK_TRUE;
        // glslang's SPIR-V 1.6 compute shaders use LocalSizeId, which needs maintenance4.
        features13.maintenance4 = VK_TRUE;
        VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
        features.pNext = &features13;
        features.features.samplerAnisotropy = supported.samplerAnisotropy;
        features.features.fillModeNonSolid = supported.fillModeNonSolid;

        std::vector<const char*> deviceExtensions;
        if (options.swapchain) deviceExtensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);

        VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
        info.pNext = &features;
        info.queueCreateInfoCount = 1;
        info.pQueueCreateInfos = &queueInfo;
        info.enabledExtensionCount = uint32_t(deviceExtensions.size());
        info.ppEnabledExtensionNames = deviceExtensions.data();
        VK_CHECK(vkCreateDevice(physicalDevice_, &info, nullptr, &device_));
        vkGetDeviceQueue(device_, queueFamily_, 0, &queue_);
        memory_ = std::make_unique<MemoryAllocator>(device_, physicalDevice_, [this](int64_t bytes) { noteAllocation(bytes); });
        descriptors_ = std::make_unique<DescriptorAllocator>(device_);
    } catch (...) {
        release();
        throw;
    }
}

VulkanContext::~VulkanContext() { release(); }

void VulkanContext::release() {
    if (device_) {
        vkDeviceWaitIdle(device_);
        descriptors_.reset();
        memory_.reset();
        vkDestroyDevice(device_, nullptr);
        device_ = VK_NULL_HANDLE;
    }
    if (messenger_) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
        if (destroy) destroy(instance_, messenger_, nullptr);
        messenger_ = VK_NULL_HANDLE;
    }
    if (instance_) {
        vkDestroyInstance(instance_, nullptr);
        instance_ = VK_NULL_HANDLE;
    }
}

namespace {

VkPhysicalDeviceDriverProperties driverProperties(VkPhysicalDevice device) {
    VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceProperties2 properties2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
    properties2.pNext = &driver;
    vkGetPhysicalDeviceProperties2(device, &properties2);
    return driver;
}

} // namespace

std::string VulkanContext::driverDescription() const {
    const VkPhysicalDeviceDriverProperties driver = driverProperties(physicalDevice_);
    return std::string(driver.driverName) + ": " + driver.driverInfo + ", driver version " +
           versionString(properties_.driverVersion);
}

std::string VulkanContext::describeDevice(const ContextOptions& options) {
    ContextOptions plain = options;
    plain.validation = false;
    VkInstance instance = VK_NULL_HANDLE;
    try {
        instance = createInstance(plain, false);
        VkPhysicalDevice device = VK_NULL_HANDLE;
        VkPhysicalDeviceProperties properties{};
        pickPhysicalDevice(instance, options.deviceFilter, device, properties);
        const VkPhysicalDeviceDriverProperties driver = driverProperties(device);
        vkDestroyInstance(instance, nullptr);
        // Mesa encodes its drivers' versions as Vulkan versions; other vendors use bits of their
        // own, so the raw number is given too.
        return std::string("Vulkan device: ") + properties.deviceName + "\nVulkan driver: " + driver.driverName + " (" +
               driver.driverInfo + "), driver version " + versionString(properties.driverVersion) + " (" +
               std::to_string(properties.driverVersion) + "), Vulkan " + versionString(properties.apiVersion) + "\n";
    } catch (const std::exception& e) {
        if (instance) vkDestroyInstance(instance, nullptr);
        return std::string("Vulkan device: none (") + e.what() + ")\n";
    }
}

std::string VulkanContext::describeDefaultDevice() {
    ContextOptions options;
    if (const char* device = std::getenv("OBSCURA_DEVICE")) options.deviceFilter = device;
    return describeDevice(options);
}

std::vector<std::string> VulkanContext::listDevices() {
    std::vector<std::string> names;
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.apiVersion = VK_API_VERSION_1_3;
    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pApplicationInfo = &app;
    VkInstance instance = VK_NULL_HANDLE;
    if (vkCreateInstance(&info, nullptr, &instance) != VK_SUCCESS) return names;
    uint32_t count = 0;
    vkEnumeratePhysicalDevices(instance, &count, nullptr);
    std::vector<VkPhysicalDevice> devices(count);
    vkEnumeratePhysicalDevices(instance, &count, devices.data());
    for (auto d : devices) {
        VkPhysicalDeviceProperties p;
        vkGetPhysicalDeviceProperties(d, &p);
        names.push_back(p.deviceName);
    }
    vkDestroyInstance(instance, nullptr);
    return names;
}

void VulkanContext::pickPhysicalDevice(VkInstance instance, const std::string& filter, VkPhysicalDevice& physicalDevice,
                                       VkPhysicalDeviceProperties& properties) {
    physicalDevice = VK_NULL_HANDLE;
    uint32_t count = 0;
    VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, nullptr));
    if (count == 0) throw DeviceError("no Vulkan device found (install mesa-vulkan-drivers for lavapipe)");
    std::vector<VkPhysicalDevice> devices(count);
    VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, devices.data()));

    std::string names;
    int bestRank = 1000;
    for (auto d : devices) {
        VkPhysicalDeviceProperties p;
        vkGetPhysicalDeviceProperties(d, &p);
        if (p.apiVersion < VK_API_VERSION_1_3) continue;
        names += std::string(names.empty() ? "" : ", ") + "'" + p.deviceName + "'";
        if (!filter.empty()) {
            if (lower(p.deviceName).find(lower(filter)) == std::string::npos) continue;
            if (bestRank < 1000) continue; // first match wins
            bestRank = 0;
            physicalDevice = d;
            properties = p;
        } else if (deviceTypeRank(p.deviceType) < bestRank) {
            bestRank = deviceTypeRank(p.deviceType);
            physicalDevice = d;
            properties = p;
        }
    }
    if (!physicalDevice) {
        if (!filter.empty())
            throw DeviceError("no Vulkan 1.3 device matches '" + filter + "'; devices: " + (names.empty() ? "none" : names));
        throw DeviceError("no Vulkan 1.3 device found; devices: " + (names.empty() ? "none" : names));
    }
}

void VulkanContext::choosePhysicalDevice(const std::string& filter) {
    pickPhysicalDevice(instance_, filter, physicalDevice_, properties_);
}

VkSampleCountFlagBits VulkanContext::supportedSampleCount(uint32_t requested) const {
    VkSampleCountFlags counts = properties_.limits.framebufferColorSampleCounts & properties_.limits.framebufferDepthSampleCounts;
    for (uint32_t s = 64; s >= 1; s /= 2)
        if (s <= requested && (counts & s)) return VkSampleCountFlagBits(s);
    return VK_SAMPLE_COUNT_1_BIT;
}

VkBool32 VKAPI_PTR VulkanContext::onValidationMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                      VkDebugUtilsMessageTypeFlagsEXT,
                                                      const VkDebugUtilsMessengerCallbackDataEXT* data, void* self) {
    auto* context = static_cast<VulkanContext*>(self);
    context->validationMessages_++;
    const char* level = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) ? "error" : "warning";
    logMessage(LogLevel::Error,
               std::string("validation ") + level + ": " + (data && data->pMessage ? data->pMessage : "(no message)"));
    return VK_FALSE;
}

} // namespace obscura
