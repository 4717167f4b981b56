// The floor of each whole-process phase of obscura-render, as minimal Vulkan programs run as
// child processes of the bench (a fresh process each, as obscura-render is). They are built on
// the engine's vk/ helpers (context, resources, commands, pipelines), but do only the phase's
// least work:
//   init      the engine's VulkanContext without validation: loader + lavapipe instance, physical
//             device, device (the features Obscura enables)
//   upload    N bytes into one RGBA8 image through a staging buffer (one submit, one wait);
//             upload-mips also fills the mip chain by linear blits
//   draw      one trivial pipeline's first draw into a 1024x1024 RGBA8 target (lavapipe compiles
//             the shaders at that draw; run it twice so Mesa's shader cache is warm)
//   readback  an RGBA8 image copied to a host buffer and into a vector, then PNG-encoded; given
//             a PNG (obscura-render's own output for the phase scene) the image is that frame, of
//             its size, so the encoder works on the same pixels as obscura-render's (deflate's
//             time depends on them), else an even colour at 1024x1024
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

#include "bench.h"
#include "image/image_io.h"
#include "vk/commands.h"
#include "vk/context.h"
#include "vk/pipelines.h"
#include "vk/resources.h"

namespace obscura::bench {
namespace {

using Clock = std::chrono::steady_clock;

double processCpuMs() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

// Wall and CPU time of a phase; CPU time counts every thread (lavapipe's too).
struct PhaseTimer {
    Clock::time_point wall0 = Clock::now();
    double cpu0 = processCpuMs();
    double wallMs() const { return std::chrono::duration<double, std::milli>(Clock::now() - wall0).count(); }
    double cpuMs() const { return processCpuMs() - cpu0; }
};

// The bluntest colour barrier: all earlier work and memory before all later work.
LayoutTransition anyToAny(VkImageLayout from, VkImageLayout to) {
    const VkPipelineStageFlags2 all = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    const VkAccessFlags2 any = VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;
    return {from, to, all, all, any, any};
}

Image colourImage(VulkanContext& ctx, uint32_t side, uint32_t mips, VkImageUsageFlags usage) {
    ImageDesc desc;
    desc.width = desc.height = side;
    desc.mipLevels = mips;
    desc.usage = usage;
    return createImage(ctx, desc);
}

void floorUpload(CommandRunner& runner, uint64_t bytes, bool mips) {
    const uint32_t side = std::max<uint32_t>(1, uint32_t(std::sqrt(double(bytes) / 4.0)));
    const uint32_t levels = mips ? uint32_t(std::floor(std::log2(double(side)))) + 1 : 1;
    const VkDeviceSize size = VkDeviceSize(side) * side * 4;
    std::vector<uint8_t> pixels(size, 128);
    Buffer staging = createBuffer(runner.context(), size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::HostVisible);
    Image image = colourImage(runner.context(), side, levels,
                              VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
    std::memcpy(staging.mapped, pixels.data(), size);
    runner.run([&](VkCommandBuffer cmd) {
        transitionImage(cmd, image, anyToAny(VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL));
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {side, side, 1};
        vkCmdCopyBufferToImage(cmd, staging.buffer, image.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
        int32_t w = int32_t(side);
        for (uint32_t level = 1; level < levels; ++level) {
            transitionImage(cmd, image, anyToAny(VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL),
                            level - 1, 1);
            VkImageBlit blit{};
            blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level - 1, 0, 1};
            blit.srcOffsets[1] = {w, w, 1};
            blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, 1};
            blit.dstOffsets[1] = {std::max(1, w / 2), std::max(1, w / 2), 1};
            vkCmdBlitImage(cmd, image.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image.image,
                           VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_LINEAR);
            w = std::max(1, w / 2);
        }
    });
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

// The pipeline and its first draw (a full-screen triangle) into a 1024x1024 target, measured
// from the pipeline's creation to the fence.
void floorDraw(CommandRunner& runner, const std::vector<uint32_t>& vs, const std::vector<uint32_t>& fs, PhaseTimer& timer) {
    VulkanContext& ctx = runner.context();
    const uint32_t size = 1024;
    Image target = colourImage(ctx, size, 1, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
    Unique<VkPipelineLayout> layout = createPipelineLayout(ctx, {}, 0, 0);

    timer = PhaseTimer{};
    GraphicsPipelineDesc desc;
    desc.vertexSpirv = &vs;
    desc.fragmentSpirv = &fs;
    desc.layout = layout;
    desc.colorFormat = target.desc.format;
    desc.cullMode = VK_CULL_MODE_NONE;
    desc.depthTest = desc.depthWrite = false;
    Unique<VkPipeline> pipeline = createGraphicsPipeline(ctx, desc);

    runner.run([&](VkCommandBuffer cmd) {
        transitionImage(cmd, target, anyToAny(VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL));
        const VkViewport viewport{0, 0, float(size), float(size), 0, 1};
        const VkRect2D scissor{{0, 0}, {size, size}};
        VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        color.imageView = target.view;
        color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
        color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
        ri.renderArea = scissor;
        ri.layerCount = 1;
        ri.colorAttachmentCount = 1;
        ri.pColorAttachments = &color;
        vkCmdBeginRendering(cmd, &ri);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
        vkCmdSetViewport(cmd, 0, 1, &viewport);
        vkCmdSetScissor(cmd, 0, 1, &scissor);
        vkCmdDraw(cmd, 3, 1, 0, 0);
        vkCmdEndRendering(cmd);
    });
}

void floorReadback(CommandRunner& runner, const std::string& framePng, double& readMs, double& readCpuMs, double& encodeMs) {
    VulkanContext& ctx = runner.context();
    const Rgba8Image frame = framePng.empty() ? Rgba8Image{} : readPng(framePng);
    const uint32_t width = framePng.empty() ? 1024 : frame.width, height = framePng.empty() ? 1024 : frame.height;
    const VkDeviceSize bytes = VkDeviceSize(width) * height * 4;
    ImageDesc desc;
    desc.width = width;
    desc.height = height;
    desc.usage = VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    Image image = createImage(ctx, desc);
    Buffer staging = createBuffer(ctx, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::HostVisible);
    // Give the image content (the frame, or a clear) outside the timed part, as a rendered frame has.
    if (!framePng.empty()) {
        uploadImage(runner, image, frame.pixels.data(), frame.pixels.size());
        runner.run([&](VkCommandBuffer cmd) {
            transitionImage(cmd, image, anyToAny(VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL));
        });
    } else {
        runner.run([&](VkCommandBuffer cmd) {
            transitionImage(cmd, image, anyToAny(VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL));
            const VkClearColorValue clear{{0.25f, 0.5f, 0.75f, 1.0f}};
            const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
            vkCmdClearColorImage(cmd, image.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &clear, 1, &range);
        });
    }

    const PhaseTimer timer;
    runner.run([&](VkCommandBuffer cmd) {
        transitionImage(cmd, image, anyToAny(VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL));
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {width, height, 1};
        vkCmdCopyImageToBuffer(cmd, image.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, staging.buffer, 1, &region);
    });
    Rgba8Image out{width, height, std::vector<uint8_t>(bytes)};
    std::memcpy(out.pixels.data(), staging.mapped, bytes);
    readMs = timer.wallMs();
    readCpuMs = timer.cpuMs();
    // The encode floor: the same library call obscura-render makes, on the same pixels.
    const auto t = Clock::now();
    const std::vector<uint8_t> png = encodePng(out);
    encodeMs = std::chrono::duration<double, std::milli>(Clock::now() - t).count();
    if (png.empty()) throw std::runtime_error("floor: empty PNG");
    if (!framePng.empty() && out.pixels != frame.pixels)
        throw std::runtime_error("floor: the frame read back differs from " + framePng);
}

} // namespace

int runFloorChild(const std::string& phase, uint64_t arg, const std::string& framePng) {
    nlohmann::json out{{"phase", phase}};
    const ContextOptions plain; // no validation, no swapchain: what obscura-render's device is
    if (phase == "init") {
        const PhaseTimer timer;
        VulkanContext ctx(plain);
        out["wall_ms"] = timer.wallMs();
        out["cpu_ms"] = timer.cpuMs();
    } else if (phase == "upload" || phase == "upload-mips") {
        VulkanContext ctx(plain);
        CommandRunner runner(ctx);
        const PhaseTimer timer;
        floorUpload(runner, arg, phase == "upload-mips");
        out["wall_ms"] = timer.wallMs();
        out["cpu_ms"] = timer.cpuMs();
        out["bytes"] = arg;
    } else if (phase == "draw") {
        glslang::InitializeProcess();
        const std::vector<uint32_t> vs = compileGlsl(EShLangVertex, kVertex), fs = compileGlsl(EShLangFragment, kFragment);
        glslang::FinalizeProcess();
        VulkanContext ctx(plain);
        CommandRunner runner(ctx);
        PhaseTimer timer;
        floorDraw(runner, vs, fs, timer);
        out["wall_ms"] = timer.wallMs();
        out["cpu_ms"] = timer.cpuMs();
    } else if (phase == "readback") {
        VulkanContext ctx(plain);
        CommandRunner runner(ctx);
        double readMs = 0, readCpuMs = 0, encodeMs = 0;
        floorReadback(runner, framePng, readMs, readCpuMs, encodeMs);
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
