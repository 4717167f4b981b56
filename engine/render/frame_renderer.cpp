#include "render/frame_renderer.h"

#include <chrono>
#include <cstring>

#include <nlohmann/json.hpp>

#include "render/background_pass.h"
#include "util/error.h"

namespace obscura {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point start) { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); }

VkFormat targetFormat(const RenderPlan& plan, const RenderOptions& options) {
    if (options.floatTarget) return VK_FORMAT_R32G32B32A32_SFLOAT;
    const bool srgb = plan.options.color == ColorMode::Srgb;
    if (options.bgraTarget) return srgb ? VK_FORMAT_B8G8R8A8_SRGB : VK_FORMAT_B8G8R8A8_UNORM;
    return srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM;
}

} // namespace

FrameRenderer::FrameRenderer(SceneResources& resources, const RenderOptions& options)
    : ctx_(resources.context()), resources_(resources), floatTarget_(options.floatTarget),
      bgraTarget_(options.bgraTarget && !options.floatTarget), drawOrdering_(options.drawOrdering), timer_(ctx_, 16) {
    const RenderPlan& plan = resources.plan();
    scene::Background background = plan.background;
    if (options.background) background = {scene::Background::Kind::Color, *options.background};
    clearColor_ = background.color; // the environment background covers it
    view_ = cameraView(resources.scene(), options.camera, float(options.width) / float(options.height));
    target_ = RenderTarget(ctx_, options.width, options.height, targetFormat(plan, options), plan.options.samples);

    const auto start = Clock::now();
    pipelines_ = resources.draws().createPipelines({target_.colorFormat(), target_.depth.desc.format, target_.samples});
    pipelineCreateMs_ = msSince(start);
    if (background.kind == scene::Background::Kind::Environment)
        background_ = std::make_unique<BackgroundPass>(ctx_, resources.compiler(), resources.gpuScene(), resources.scene(),
                                                       resources.sceneCube(), target_.colorFormat(), target_.depth.desc.format,
                                                       target_.samples);
    frame_ = resources.draws().createFrameUniforms();
}

FrameRenderer::~FrameRenderer() { vkDeviceWaitIdle(ctx_.device()); }

void FrameRenderer::resizeTarget(uint32_t width, uint32_t height) {
    if (width == target_.width && height == target_.height) return;
    vkDeviceWaitIdle(ctx_.device()); // the old target may still be in use by a frame in flight
    target_ = RenderTarget(ctx_, width, height, target_.colorFormat(), uint32_t(target_.samples));
}

RendererCounters FrameRenderer::counters() const {
    RendererCounters c;
    c.pipelinesCreated = resources_.draws().pipelinesCreated() + (background_ ? 1 : 0);
    c.descriptorSetsAllocated = resources_.descriptorSetsAllocated() + 1; // + this target's frame uniforms
    c.frames = frames_;
    c.steadyStateAllocations = steadyStateAllocations_;
    return c;
}

void FrameRenderer::recordScenePass(VkCommandBuffer cmd) {
    const VkPipelineStageFlags2 colorOut = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
    const VkPipelineStageFlags2 depthStages =
        VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    const bool msaa = target_.samples != VK_SAMPLE_COUNT_1_BIT;
    transitionImage(cmd, target_.color,
                    {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                     colorOut, VK_ACCESS_2_MEMORY_READ_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT});
    if (msaa)
        transitionImage(cmd, target_.colorMsaa,
                        {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, colorOut, colorOut,
                         VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT});
    transitionImage(cmd, target_.depth,
                    {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, depthStages, depthStages,
                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT});

    VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    color.imageView = msaa ? target_.colorMsaa.view : target_.color.view;
    color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    color.storeOp = msaa ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE;
    color.clearValue.color = {{clearColor_.r, clearColor_.g, clearColor_.b, clearColor_.a}};
    if (msaa) {
        color.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
        color.resolveImageView = target_.color.view;
        color.resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    }
    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depth.imageView = target_.depth.view;
    depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    depth.clearValue.depthStencil = {1.0f, 0};
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, {target_.width, target_.height}};
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachments = &color;
    rendering.pDepthAttachment = &depth;
    vkCmdBeginRendering(cmd, &rendering);
    // Opaque meshes, then the background where they left the cleared depth, then blended
    // meshes over both.
    const VkExtent2D extent{target_.width, target_.height};
    const SceneDraws& draws = resources_.draws();
    draws.record(cmd, view_, frame_.set(), pipelines_, extent, {.groups = DrawGroups::Opaque, .ordering = drawOrdering_});
    if (background_) background_->record(cmd, view_, extent);
    draws.record(cmd, view_, frame_.set(), pipelines_, extent, {.groups = DrawGroups::Blended, .ordering = drawOrdering_});
    vkCmdEndRendering(cmd);
    transitionImage(cmd, target_.color,
                    {VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, colorOut,
                     VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_ACCESS_2_TRANSFER_READ_BIT});
}

void FrameRenderer::renderFrame() {
    const auto uploadStart = Clock::now();
    resources_.gpuScene().finishUploads(); // the textures' mip chains were built beside the set-up
    textureUploadMs_ += msSince(uploadStart);
    const int64_t allocatedBefore = ctx_.allocatedBytes();
    frame_.write(SceneDraws::frameData(view_, resources_.lights()));
    resources_.prepareFrame(view_);
    std::vector<PassTiming> passes;
    const auto wallStart = Clock::now();
    uint32_t interval = 0;
    resources_.runner().run([&](VkCommandBuffer cmd) {
        timer_.reset(cmd);
        resources_.recordMapBuilds(cmd, view_, timer_, interval, passes);
        timer_.begin(cmd, interval);
        recordScenePass(cmd);
        timer_.end(cmd, interval);
        passes.push_back({"scene", "graphics", 0});
        interval++;
    });
    const double wallMs = msSince(wallStart);
    for (uint32_t i = 0; i < passes.size(); ++i) {
        const double ms = timer_.ms(i);
        passes[i].ms = ms >= 0 ? ms : wallMs / double(passes.size());
    }
    resources_.noteTimings(passes);
    lastPasses_ = std::move(passes);
    if (frames_ > 0 && ctx_.allocatedBytes() != allocatedBefore) steadyStateAllocations_++;
    frames_++;
}

Rgba8Image FrameRenderer::readRgba8() {
    if (floatTarget_) throw DeviceError("readRgba8: the target is a float target");
    if (bgraTarget_) throw DeviceError("readRgba8: the target is BGRA (RenderOptions::bgraTarget)");
    Rgba8Image out;
    out.width = target_.width;
    out.height = target_.height;
    out.pixels = readImage(resources_.runner(), target_.color, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    return out;
}

void FrameRenderer::readRgba8Rows(const Rgba8RowSink& sink) {
    if (floatTarget_) throw DeviceError("readRgba8Rows: the target is a float target");
    if (bgraTarget_) throw DeviceError("readRgba8Rows: the target is BGRA (RenderOptions::bgraTarget)");
    // 64 rows of a 1024-wide target: small enough to stay in the cache between the copy and
    // the consumer, large enough that the per-band submission costs little.
    const size_t bandBytes = size_t(256) << 10;
    readImageBands(resources_.runner(), target_.color, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, bandBytes,
                   [&](const uint8_t* rows, uint32_t, uint32_t rowCount) { sink(rows, rowCount); });
}

RgbaFloatImage FrameRenderer::readFloat() {
    if (!floatTarget_) throw DeviceError("readFloat: the target is not a float target");
    const auto bytes = readImage(resources_.runner(), target_.color, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    RgbaFloatImage out;
    out.width = target_.width;
    out.height = target_.height;
    out.pixels.resize(bytes.size() / sizeof(float));
    std::memcpy(out.pixels.data(), bytes.data(), bytes.size());
    return out;
}

nlohmann::json FrameRenderer::memoryJson() const {
    nlohmann::json j;
    j["target_bytes"] = target_.bytes();
    j["texture_bytes"] = resources_.gpuScene().textureBytes();
    j["device_allocated_bytes"] = ctx_.allocatedBytes();
    j["device_peak_bytes"] = ctx_.peakAllocatedBytes();
    return j;
}

} // namespace obscura
