// The floor of each whole-process phase of obscura-render, as minimal Vulkan programs run as
// child processes of the bench (a fresh process each, as obscura-render is):
//   init      loader + lavapipe instance, physical device, device (the features Obscura enables)
//   upload    N bytes into one RGBA8 image through a staging buffer (one submit, one wait);
//             upload-mips also fills the mip chain by linear blits, as Obscura's uploads do
//   draw      one trivial pipeline's first draw into a 1024x1024 RGBA8 target (lavapipe compiles
//             the shaders at that draw; run it twice so Mesa's shader cache is warm)
//   readback  a 1024x1024 RGBA8 image copied to a host buffer and into a vector, then PNG-encoded
// Each prints one JSON object on stdout: the phase's wall and CPU time (ms).
#include <sys/resource.h>
#include <time.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#include <vulkan/vulkan.h>

#include "bench.h"
#include "image/image_io.h"

namespace obscura::bench {
namespace {

using Clock = std::chrono::steady_clock;

double processCpuMs() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

void check(VkResult r, const char* what) {
    if (r != VK_SUCCESS) throw std::runtime_error(std::string("floor: ") + what + " failed (VkResult " + std::to_string(r) + ")");
}

// Wall and CPU time of a phase; CPU time counts every thread (lavapipe's too).
struct PhaseTimer {
    Clock::time_point wall0 = Clock::now();
    double cpu0 = processCpuMs();
    double wallMs() const { return std::chrono::duration<double, std::milli>(Clock::now() - wall0).count(); }
    double cpuMs() const { return processCpuMs() - cpu0; }
};

struct MinimalDevice {
    VkInstance instance = VK_NULL_HANDLE;
    VkPhysicalDevice physical = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    VkQueue queue = VK_NULL_HANDLE;
    VkCommandPool pool = VK_NULL_HANDLE;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VkFence fence = VK_NULL_HANDLE;
    uint32_t memoryType = 0;

    MinimalDevice() {
        VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
        app.apiVersion = VK_API_VERSION_1_3;
        VkInstanceCreateInfo ii{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
        ii.pApplicationInfo = &app;
        check(vkCreateInstance(&ii, nullptr, &instance), "vkCreateInstance");
        uint32_t count = 0;
        check(vkEnumeratePhysicalDevices(instance, &count, nullptr), "vkEnumeratePhysicalDevices");
        std::vector<VkPhysicalDevice> devices(count);
        check(vkEnumeratePhysicalDevices(instance, &count, devices.data()), "vkEnumeratePhysicalDevices");
        for (VkPhysicalDevice d : devices) {
            VkPhysicalDeviceProperties p{};
            vkGetPhysicalDeviceProperties(d, &p);
            if (p.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU || !physical) physical = d;
        }
        if (!physical) throw std::runtime_error("floor: no Vulkan device");
        float priority = 1.0f;
        VkDeviceQueueCreateInfo qi{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
        qi.queueCount = 1;
        qi.pQueuePriorities = &priority; // lavapipe's family 0 does graphics and compute
        VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
        f13.dynamicRendering = f13.synchronization2 = f13.maintenance4 = VK_TRUE;
        VkDeviceCreateInfo di{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
        di.pNext = &f13;
        di.queueCreateInfoCount = 1;
        di.pQueueCreateInfos = &qi;
        check(vkCreateDevice(physical, &di, nullptr, &device), "vkCreateDevice");
        vkGetDeviceQueue(device, 0, 0, &queue);
        VkPhysicalDeviceMemoryProperties mp{};
        vkGetPhysicalDeviceMemoryProperties(physical, &mp);
        const VkMemoryPropertyFlags want = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
        for (uint32_t i = 0; i < mp.memoryTypeCount; ++i)
            if ((mp.memoryTypes[i].propertyFlags & want) == want) {
                memoryType = i;
                break;
            }
    }
    void createCommands() {
        VkCommandPoolCreateInfo pi{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
        check(vkCreateCommandPool(device, &pi, nullptr, &pool), "vkCreateCommandPool");
        VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        ai.commandPool = pool;
        ai.commandBufferCount = 1;
        check(vkAllocateCommandBuffers(device, &ai, &cmd), "vkAllocateCommandBuffers");
        VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        check(vkCreateFence(device, &fi, nullptr, &fence), "vkCreateFence");
    }
    void begin() {
        VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
        bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
        check(vkBeginCommandBuffer(cmd, &bi), "vkBeginCommandBuffer");
    }
    void submitAndWait() {
        check(vkEndCommandBuffer(cmd), "vkEndCommandBuffer");
        VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
        si.commandBufferCount = 1;
        si.pCommandBuffers = &cmd;
        check(vkQueueSubmit(queue, 1, &si, fence), "vkQueueSubmit");
        check(vkWaitForFences(device, 1, &fence, VK_TRUE, UINT64_MAX), "vkWaitForFences");
        check(vkResetFences(device, 1, &fence), "vkResetFences");
    }
    VkDeviceMemory allocate(VkMemoryRequirements req) {
        VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
        ai.allocationSize = req.size;
        ai.memoryTypeIndex = memoryType;
        VkDeviceMemory m = VK_NULL_HANDLE;
        check(vkAllocateMemory(device, &ai, nullptr, &m), "vkAllocateMemory");
        return m;
    }
    VkBuffer buffer(VkDeviceSize size, VkBufferUsageFlags usage, void** mapped) {
        VkBufferCreateInfo bi{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
        bi.size = size;
        bi.usage = usage;
        VkBuffer b = VK_NULL_HANDLE;
        check(vkCreateBuffer(device, &bi, nullptr, &b), "vkCreateBuffer");
        VkMemoryRequirements req{};
        vkGetBufferMemoryRequirements(device, b, &req);
        VkDeviceMemory m = allocate(req);
        check(vkBindBufferMemory(device, b, m, 0), "vkBindBufferMemory");
        check(vkMapMemory(device, m, 0, VK_WHOLE_SIZE, 0, mapped), "vkMapMemory");
        return b;
    }
    VkImage image(uint32_t w, uint32_t h, uint32_t mips, VkImageUsageFlags usage) {
        VkImageCreateInfo ii{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
        ii.imageType = VK_IMAGE_TYPE_2D;
        ii.format = VK_FORMAT_R8G8B8A8_UNORM;
        ii.extent = {w, h, 1};
        ii.mipLevels = mips;
        ii.arrayLayers = 1;
        ii.samples = VK_SAMPLE_COUNT_1_BIT;
        ii.usage = usage;
        VkImage img = VK_NULL_HANDLE;
        check(vkCreateImage(device, &ii, nullptr, &img), "vkCreateImage");
        VkMemoryRequirements req{};
        vkGetImageMemoryRequirements(device, img, &req);
        check(vkBindImageMemory(device, img, allocate(req), 0), "vkBindImageMemory");
        return img;
    }
    // Objects are left to process exit: the floor is what a phase costs, not tear-down.
};

void barrier(VkCommandBuffer cmd, VkImage image, VkImageLayout from, VkImageLayout to, uint32_t mip = 0,
             uint32_t mips = VK_REMAINING_MIP_LEVELS) {
    VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    b.srcStageMask = b.dstStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    b.srcAccessMask = b.dstAccessMask = VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;
    b.oldLayout = from;
    b.newLayout = to;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image;
    b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, mip, mips, 0, 1};
    VkDependencyInfo d{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    d.imageMemoryBarrierCount = 1;
    d.pImageMemoryBarriers = &b;
    vkCmdPipelineBarrier2(cmd, &d);
}

void floorUpload(MinimalDevice& d, uint64_t bytes, bool mips) {
    const uint32_t side = std::max<uint32_t>(1, uint32_t(std::sqrt(double(bytes) / 4.0)));
    const uint32_t levels = mips ? uint32_t(std::floor(std::log2(double(side)))) + 1 : 1;
    const VkDeviceSize size = VkDeviceSize(side) * side * 4;
    std::vector<uint8_t> pixels(size, 128);
    void* mapped = nullptr;
    VkBuffer staging = d.buffer(size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, &mapped);
    VkImage image = d.image(side, side, levels,
                            VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
    std::memcpy(mapped, pixels.data(), size);
    d.begin();
    barrier(d.cmd, image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {side, side, 1};
    vkCmdCopyBufferToImage(d.cmd, staging, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    int32_t w = int32_t(side);
    for (uint32_t level = 1; level < levels; ++level) {
        barrier(d.cmd, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, level - 1, 1);
        VkImageBlit blit{};
        blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level - 1, 0, 1};
        blit.srcOffsets[1] = {w, w, 1};
        blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, 1};
        blit.dstOffsets[1] = {std::max(1, w / 2), std::max(1, w / 2), 1};
        vkCmdBlitImage(d.cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit,
                       VK_FILTER_LINEAR);
        w = std::max(1, w / 2);
    }
    d.submitAndWait();
}

const char* kVertex = R"(#version 450
void main() {
    vec2 p = vec2((gl_VertexIndex & 1) * 4 - 1, (gl_VertexIndex & 2) * 2 - 1);
    gl_Position = vec4(p, 0.5, 1.0);
})";
const char* kFragment = R"(#version 450
layout(location = 0) out vec4 color;
void main() { color = vec4(0.2, 0.4, 0.6, 1.0); })";

std::vector<uint32_t> compileGlsl(EShLanguage stage, const char* source) {
    glslang::TShader shader(stage);
    shader.setStrings(&source, 1);
    shader.setEnvInput(glslang::EShSourceGlsl, stage, glslang::EShClientVulkan, 100);
    shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_3);
    shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_6);
    const EShMessages messages = EShMessages(EShMsgSpvRules | EShMsgVulkanRules);
    if (!shader.parse(GetDefaultResources(), 460, false, messages))
        throw std::runtime_error(std::string("floor: GLSL: ") + shader.getInfoLog());
    glslang::TProgram program;
    program.addShader(&shader);
    if (!program.link(messages)) throw std::runtime_error(std::string("floor: GLSL link: ") + program.getInfoLog());
    std::vector<uint32_t> spirv;
    glslang::GlslangToSpv(*program.getIntermediate(stage), spirv);
    return spirv;
}

VkShaderModule module(MinimalDevice& d, const std::vector<uint32_t>& spirv) {
    VkShaderModuleCreateInfo ci{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    ci.codeSize = spirv.size() * 4;
    ci.pCode = spirv.data();
    VkShaderModule m = VK_NULL_HANDLE;
    check(vkCreateShaderModule(d.device, &ci, nullptr, &m), "vkCreateShaderModule");
    return m;
}

// The pipeline and its first draw (a full-screen triangle) into a 1024x1024 target, measured
// from vkCreateGraphicsPipelines to the fence.
void floorDraw(MinimalDevice& d, const std::vector<uint32_t>& vs, const std::vector<uint32_t>& fs, PhaseTimer& timer) {
    const uint32_t size = 1024;
    VkImage target = d.image(size, size, 1, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
    VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    vi.image = target;
    vi.viewType = VK_IMAGE_VIEW_TYPE_2D;
    vi.format = VK_FORMAT_R8G8B8A8_UNORM;
    vi.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VkImageView view = VK_NULL_HANDLE;
    check(vkCreateImageView(d.device, &vi, nullptr, &view), "vkCreateImageView");
    VkShaderModule vm = module(d, vs), fm = module(d, fs);
    VkPipelineLayoutCreateInfo li{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    VkPipelineLayout layout = VK_NULL_HANDLE;
    check(vkCreatePipelineLayout(d.device, &li, nullptr, &layout), "vkCreatePipelineLayout");

    timer = PhaseTimer{};
    VkPipelineShaderStageCreateInfo stages[2] = {{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO},
                                                 {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO}};
    stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
    stages[0].module = vm;
    stages[0].pName = "main";
    stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
    stages[1].module = fm;
    stages[1].pName = "main";
    VkPipelineVertexInputStateCreateInfo vertexInput{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkViewport viewport{0, 0, float(size), float(size), 0, 1};
    VkRect2D scissor{{0, 0}, {size, size}};
    VkPipelineViewportStateCreateInfo viewportState{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewportState.viewportCount = viewportState.scissorCount = 1;
    viewportState.pViewports = &viewport;
    viewportState.pScissors = &scissor;
    VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.lineWidth = 1;
    VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    VkPipelineColorBlendAttachmentState blendAttachment{};
    blendAttachment.colorWriteMask = 0xF;
    VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    blend.attachmentCount = 1;
    blend.pAttachments = &blendAttachment;
    const VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
    VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachmentFormats = &format;
    VkGraphicsPipelineCreateInfo pi{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
    pi.pNext = &rendering;
    pi.stageCount = 2;
    pi.pStages = stages;
    pi.pVertexInputState = &vertexInput;
    pi.pInputAssemblyState = &assembly;
    pi.pViewportState = &viewportState;
    pi.pRasterizationState = &raster;
    pi.pMultisampleState = &multisample;
    pi.pColorBlendState = &blend;
    pi.layout = layout;
    VkPipeline pipeline = VK_NULL_HANDLE;
    check(vkCreateGraphicsPipelines(d.device, VK_NULL_HANDLE, 1, &pi, nullptr, &pipeline), "vkCreateGraphicsPipelines");

    d.begin();
    barrier(d.cmd, target, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    color.imageView = view;
    color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
    ri.renderArea = scissor;
    ri.layerCount = 1;
    ri.colorAttachmentCount = 1;
    ri.pColorAttachments = &color;
    vkCmdBeginRendering(d.cmd, &ri);
    vkCmdBindPipeline(d.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    vkCmdDraw(d.cmd, 3, 1, 0, 0);
    vkCmdEndRendering(d.cmd);
    d.submitAndWait();
}

void floorReadback(MinimalDevice& d, double& readMs, double& readCpuMs, double& encodeMs) {
    const uint32_t size = 1024;
    const VkDeviceSize bytes = VkDeviceSize(size) * size * 4;
    VkImage image = d.image(size, size, 1, VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT);
    void* mapped = nullptr;
    VkBuffer staging = d.buffer(bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, &mapped);
    // Give the image content (a clear) outside the timed part, as a rendered frame has.
    d.begin();
    barrier(d.cmd, image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
    VkClearColorValue clear{{0.25f, 0.5f, 0.75f, 1.0f}};
    VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vkCmdClearColorImage(d.cmd, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &clear, 1, &range);
    d.submitAndWait();

    const PhaseTimer timer;
    d.begin();
    barrier(d.cmd, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {size, size, 1};
    vkCmdCopyImageToBuffer(d.cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, staging, 1, &region);
    d.submitAndWait();
    Rgba8Image out{size, size, std::vector<uint8_t>(bytes)};
    std::memcpy(out.pixels.data(), mapped, bytes);
    readMs = timer.wallMs();
    readCpuMs = timer.cpuMs();
    // The encode floor: the same library call obscura-render makes, on an even image.
    const auto t = Clock::now();
    const std::vector<uint8_t> png = encodePng(out);
    encodeMs = std::chrono::duration<double, std::milli>(Clock::now() - t).count();
    if (png.empty()) throw std::runtime_error("floor: empty PNG");
}

} // namespace

int runFloorChild(const std::string& phase, uint64_t arg) {
    nlohmann::json out{{"phase", phase}};
    if (phase == "init") {
        const PhaseTimer timer;
        MinimalDevice d;
        out["wall_ms"] = timer.wallMs();
        out["cpu_ms"] = timer.cpuMs();
    } else if (phase == "upload" || phase == "upload-mips") {
        MinimalDevice d;
        d.createCommands();
        const PhaseTimer timer;
        floorUpload(d, arg, phase == "upload-mips");
        out["wall_ms"] = timer.wallMs();
        out["cpu_ms"] = timer.cpuMs();
        out["bytes"] = arg;
    } else if (phase == "draw") {
        glslang::InitializeProcess();
        const std::vector<uint32_t> vs = compileGlsl(EShLangVertex, kVertex), fs = compileGlsl(EShLangFragment, kFragment);
        glslang::FinalizeProcess();
        MinimalDevice d;
        d.createCommands();
        PhaseTimer timer;
        floorDraw(d, vs, fs, timer);
        out["wall_ms"] = timer.wallMs();
        out["cpu_ms"] = timer.cpuMs();
    } else if (phase == "readback") {
        MinimalDevice d;
        d.createCommands();
        double readMs = 0, readCpuMs = 0, encodeMs = 0;
        floorReadback(d, readMs, readCpuMs, encodeMs);
        out["wall_ms"] = readMs;
        out["cpu_ms"] = readCpuMs;
        out["png_encode_ms"] = encodeMs;
    } else {
        std::fprintf(stderr, "obscura-bench: unknown floor phase '%s'\n", phase.c_str());
        return 2;
    }
    std::printf("%s\n", out.dump().c_str());
    return 0;
}

} // namespace obscura::bench
