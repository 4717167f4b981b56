#include "render/renderer.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "raytrace/ray_scene.h"
#include "render/background_pass.h"
#include "render/maps/map_passes.h"
#include "render/maps/scene_cube_pass.h"
#include "util/error.h"
#include "vk/check.h"
#include "vk/pipelines.h"

namespace obscura {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point start) { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); }

VkFormat targetFormat(const RenderPlan& plan, const RenderOptions& options) {
    if (options.floatTarget) return VK_FORMAT_R32G32B32A32_SFLOAT;
    return plan.options.color == ColorMode::Srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM;
}

// glTF metallic-roughness onto the GL lighting equation (README, "Lighting"):
// kd = base (1 - metallic), ks = mix(0.04, base, metallic), n = 2 / alpha^2 - 2 with
// alpha = roughness^2 (the Blinn-Phong exponent matching a Beckmann lobe), clamped to [1, 10^4].
void convertMaterial(const scene::Material& m, GpuMaterialData& out) {
    const glm::vec3 base(m.baseColorFactor);
    out.baseColorFactor = m.baseColorFactor;
    out.emissiveAlphaCutoff = glm::vec4(m.emissiveFactor, m.alphaCutoff);
    out.diffuseMetallic = glm::vec4(base * (1.0f - m.metallic), m.metallic);
    const float alpha = std::max(m.roughness * m.roughness, 1e-3f);
    const float n = std::clamp(2.0f / (alpha * alpha) - 2.0f, 1.0f, 1e4f);
    out.specularShininess = glm::vec4(glm::mix(glm::vec3(0.04f), base, m.metallic), n);
    out.baseColorUvTransform = glm::mat4(m.baseColorTexture.uvTransform);
    out.textureMatrix = glm::mat4(1.0f);
    if (m.texgen)
        for (int c = 0; c < 4; ++c) out.texgenPlanes[c] = glm::vec4(m.texgen->coords[c].plane);
    out.bumpParams.y = m.normalScale;
    if (m.bump) out.bumpParams.x = m.bump->scale;
}

// A light's direction as a unit vector; a zero one (no direction) stays zero instead of NaN,
// so the shaders' cosines with it are 0.
glm::vec3 unitOrZero(const glm::dvec3& v) {
    const glm::vec3 f(v);
    return glm::dot(f, f) > 0.0f ? glm::normalize(f) : glm::vec3(0.0f);
}

} // namespace

Renderer::Renderer(VulkanContext& ctx, ShaderCompiler& compiler, const scene::Scene& scene, const RenderPlan& plan,
                   const RenderOptions& options)
    : ctx_(ctx), compiler_(compiler), scene_(scene), plan_(plan), options_(options), runner_(ctx), timer_(ctx, 16) {
    if (options.background) plan_.background = {scene::Background::Kind::Color, *options.background};
    lights_ = scene.lights;
    const float aspect = float(options.width) / float(options.height);
    view_ = cameraView(scene, options.camera, aspect);

    auto start = Clock::now();
    target_ = RenderTarget(ctx, options.width, options.height, targetFormat(plan, options), plan.options.samples);
    gpuScene_ = std::make_unique<GpuScene>(ctx, runner_, scene, plan.options.color);
    if (plan.rayTracing)
        rayScene_ = std::make_unique<raytrace::RayScene>(ctx, scene, VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT);
    uploadMs_ = msSince(start);

    createLayouts();
    start = Clock::now();
    createPipelines();
    pipelineCreateMs_ = msSince(start);
    if (plan.sceneEnvironment) sceneCube_ = std::make_unique<SceneCubePass>(ctx, compiler, *this, scene, plan);
    if (plan_.drawsEnvironmentBackground()) {
        background_ = std::make_unique<BackgroundPass>(ctx, compiler, *gpuScene_, scene, sceneCube_.get(), target_.colorFormat(),
                                                       target_.depth.desc.format, target_.samples);
        counters_.pipelinesCreated++;
    }
    if (!plan.maps.empty() || !plan.luts.empty())
        maps_ = std::make_unique<MapPasses>(ctx, compiler, runner_, *gpuScene_, scene, plan, sceneCube_.get());
    start = Clock::now();
    createDescriptorSets();
    uploadMs_ += msSince(start);
}

Renderer::~Renderer() { vkDeviceWaitIdle(ctx_.device()); }

void Renderer::createLayouts() {
    const VkShaderStageFlags vf = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    frameLayout_ = createDescriptorSetLayout(ctx_, {{BINDING_FRAME_UNIFORMS, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, vf}});
    materialLayout_ =
        createDescriptorSetLayout(ctx_, {{BINDING_MATERIAL_UNIFORMS, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, vf},
                                         {BINDING_BASE_COLOR_TEXTURE, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, vf},
                                         {BINDING_EFFECT_TEXTURE, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, vf},
                                         {BINDING_DETAIL_TEXTURE, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, vf},
                                         {BINDING_SHADING_TABLE, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, vf}});
    std::vector<VkDescriptorSetLayout> sets{frameLayout_, materialLayout_};
    if (rayScene_) sets.push_back(rayScene_->layout()); // set 2: the BVH (shaders/raytrace.glsl)
    pipelineLayout_ = createPipelineLayout(ctx_, sets, sizeof(GpuDrawData), VK_SHADER_STAGE_VERTEX_BIT);
}

void Renderer::createPipelines() {
    pipelines_ = createMeshPipelines(target_.colorFormat(), target_.depth.desc.format, target_.samples);
}

std::vector<Unique<VkPipeline>> Renderer::createMeshPipelines(VkFormat colorFormat, VkFormat depthFormat,
                                                              VkSampleCountFlagBits samples, bool mirroredView) {
    std::vector<Unique<VkPipeline>> out;
    for (const auto& planned : plan_.pipelines) {
        const auto vert = compiler_.compile(ShaderStage::Vertex, "mesh.vert", planned.defines);
        const auto frag = compiler_.compile(ShaderStage::Fragment, "mesh.frag", planned.defines);
        GraphicsPipelineDesc desc;
        desc.vertexSpirv = &vert;
        desc.fragmentSpirv = &frag;
        desc.vertexBindings = {{0, sizeof(scene::Vertex), VK_VERTEX_INPUT_RATE_VERTEX},
                               {1, sizeof(GpuInstance), VK_VERTEX_INPUT_RATE_INSTANCE}};
        desc.vertexAttributes = {
            {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(scene::Vertex, position)},
            {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(scene::Vertex, normal)},
            {2, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(scene::Vertex, uv0)},
            {3, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(scene::Vertex, color)},
            {4, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(scene::Vertex, tangent)},
        };
        for (uint32_t c = 0; c < 7; ++c) // GpuInstance: local (4 columns), then the normal matrix's 3
            desc.vertexAttributes.push_back({5 + c, 1, VK_FORMAT_R32G32B32A32_SFLOAT, uint32_t(c * sizeof(glm::vec4))});
        desc.layout = pipelineLayout_;
        desc.colorFormat = colorFormat;
        desc.depthFormat = depthFormat;
        desc.samples = samples;
        desc.cullMode = VK_CULL_MODE_BACK_BIT; // dynamic: double-sided materials draw with none
        desc.dynamicCullMode = true;
        // glTF fronts are counter-clockwise. Vulkan's front-face test works in framebuffer
        // coordinates (y down) and the projection's Y flip mirrors the image into them, so the
        // two flips cancel and counter-clockwise stays front (checked by the winding test).
        desc.frontFace = mirroredView ? VK_FRONT_FACE_CLOCKWISE : VK_FRONT_FACE_COUNTER_CLOCKWISE;
        const bool blend = planned.features.alphaMode == scene::AlphaMode::Blend;
        desc.depthWrite = !blend;
        desc.alphaBlend = blend;
        out.push_back(createGraphicsPipeline(ctx_, desc));
        counters_.pipelinesCreated++;
    }
    return out;
}

void Renderer::createDescriptorSets() {
    const uint32_t materialSlots = uint32_t(scene_.materials.size() + 1);
    descriptorPool_ = createDescriptorPool(
        ctx_, materialSlots + 1,
        {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, materialSlots + 1}, {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, materialSlots * 4}});
    frameBuffer_ = createBuffer(ctx_, sizeof(GpuFrameData), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, MemoryUse::HostVisible);
    frameSet_ = allocateDescriptorSet(ctx_, descriptorPool_, frameLayout_);
    counters_.descriptorSetsAllocated++;
    writeBufferDescriptor(ctx_, frameSet_, BINDING_FRAME_UNIFORMS, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, frameBuffer_.buffer, 0,
                          sizeof(GpuFrameData));

    const VkDeviceSize align = std::max<VkDeviceSize>(ctx_.limits().minUniformBufferOffsetAlignment, 16);
    materialStride_ = (sizeof(GpuMaterialData) + align - 1) / align * align;
    materialBuffer_ =
        createBuffer(ctx_, materialStride_ * materialSlots, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, MemoryUse::HostVisible);
    materialSets_.assign(materialSlots, VK_NULL_HANDLE);
    const VkImageLayout readOnly = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    const VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    for (int material = -1; material < int(scene_.materials.size()); ++material) {
        if (plan_.pipelineOf(material) < 0) continue; // not drawn: no descriptor set
        const scene::Material& m = scene::materialOf(scene_, material);
        VkDescriptorSet set = allocateDescriptorSet(ctx_, descriptorPool_, materialLayout_);
        counters_.descriptorSetsAllocated++;
        materialSets_[size_t(material + 1)] = set;
        for (uint32_t binding :
             {BINDING_BASE_COLOR_TEXTURE, BINDING_EFFECT_TEXTURE, BINDING_DETAIL_TEXTURE, BINDING_SHADING_TABLE})
            writeImageDescriptor(ctx_, set, binding, sampled, gpuScene_->placeholder().view, gpuScene_->placeholderSampler(),
                                 readOnly);
        writeBufferDescriptor(ctx_, set, BINDING_MATERIAL_UNIFORMS, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, materialBuffer_.buffer,
                              materialStride_ * VkDeviceSize(material + 1), sizeof(GpuMaterialData));
        if (m.baseColorTexture) {
            const scene::Texture& t = scene_.textures[size_t(m.baseColorTexture.texture)];
            writeImageDescriptor(ctx_, set, BINDING_BASE_COLOR_TEXTURE, sampled, gpuScene_->texture2D(t.image, true).view,
                                 gpuScene_->sampler(t.sampler), readOnly);
        }
        if (m.bump) {
            const scene::Texture& t = scene_.textures[size_t(m.bump->heightTexture)];
            writeImageDescriptor(ctx_, set, BINDING_DETAIL_TEXTURE, sampled, gpuScene_->texture2D(t.image, false).view,
                                 gpuScene_->sampler(t.sampler), readOnly);
        } else if (m.normalTexture) {
            const scene::Texture& t = scene_.textures[size_t(m.normalTexture.texture)];
            writeImageDescriptor(ctx_, set, BINDING_DETAIL_TEXTURE, sampled, gpuScene_->texture2D(t.image, false).view,
                                 gpuScene_->sampler(t.sampler), readOnly);
        }
        if (const int lut = plan_.lutOf(material); lut >= 0)
            writeImageDescriptor(ctx_, set, BINDING_SHADING_TABLE, sampled, maps_->lutImage(lut).view, maps_->lutSampler(lut),
                                 readOnly);
        const bool effectSampled = plan_.pipelines[size_t(plan_.pipelineOf(material))].features.texgen;
        if (m.texgen && effectSampled) { // a ConstantColor plan (the bench's floor) samples nothing
            const auto& src = m.texgen->source;
            const std::string where = "materials[" + std::to_string(material) + "].extensions.OBSCURA_texgen";
            switch (src.kind) {
            case scene::TextureSourceKind::Texture2D: {
                const scene::Texture& t = scene_.textures[size_t(src.texture)];
                writeImageDescriptor(ctx_, set, BINDING_EFFECT_TEXTURE, sampled, gpuScene_->texture2D(t.image, true).view,
                                     gpuScene_->sampler(t.sampler), readOnly);
                break;
            }
            case scene::TextureSourceKind::Cube:
                writeImageDescriptor(
                    ctx_, set, BINDING_EFFECT_TEXTURE, sampled, gpuScene_->cubeTexture(src.faces, true, where).view,
                    src.cubeSampler >= 0 ? gpuScene_->sampler(src.cubeSampler) : gpuScene_->cubeSampler(), readOnly);
                break;
            case scene::TextureSourceKind::Generated:
                if (src.generated == scene::GeneratedMap::RayTraced) break; // traced per pixel: no map
                writeImageDescriptor(ctx_, set, BINDING_EFFECT_TEXTURE, sampled, maps_->image(src.generated).view,
                                     maps_->sampler(src.generated), readOnly);
                break;
            }
        }
    }
}

void Renderer::setView(const ViewSetup& view) { view_ = view; }

void Renderer::resizeTarget(uint32_t width, uint32_t height) {
    if (width == target_.width && height == target_.height) return;
    vkDeviceWaitIdle(ctx_.device()); // the old target may still be in use by a frame in flight
    const uint32_t samples = uint32_t(target_.samples);
    target_ = RenderTarget(ctx_, width, height, target_.colorFormat(), samples);
    options_.width = width;
    options_.height = height;
}

void Renderer::setLights(const std::vector<scene::Light>& lights) {
    if (lightKindsOf(lights) != plan_.lights)
        throw std::invalid_argument("Renderer::setLights: the number or kinds of the lights differ from those the render "
                                    "plan compiled in (build a new plan and renderer)");
    lights_ = lights;
}

void Renderer::updateFrameData() {
    GpuFrameData data{};
    fillFrameData(view_, data);
    std::memcpy(frameBuffer_.mapped, &data, sizeof(data));
}

void Renderer::fillFrameData(const ViewSetup& view, GpuFrameData& data) const {
    data.projection = view.projection;
    data.viewInverse = glm::mat4(glm::inverse(view.view));
    data.ambientLight = glm::vec4(0.1f, 0.1f, 0.1f, 0.0f);
    const glm::dmat3 rotation(view.view);
    int count = 0;
    for (const auto& light : lights_) {
        if (count == kMaxLights) break;
        GpuLight& g = data.lights[count++];
        g.color = glm::vec4(light.color * light.intensity, 0.0f);
        if (light.type == scene::Light::Type::Directional) {
            g.position = glm::vec4(unitOrZero(rotation * glm::dvec3(-light.direction)), 0.0f);
        } else {
            g.position = glm::vec4(glm::vec3(view.view * glm::dvec4(glm::dvec3(light.position), 1.0)), 1.0f);
        }
        g.spotDirection = glm::vec4(unitOrZero(rotation * glm::dvec3(light.direction)), std::cos(light.outerConeAngle));
        g.params = glm::vec4(std::cos(light.innerConeAngle), light.range,
                             float(light.type == scene::Light::Type::Directional ? LIGHT_DIRECTIONAL
                                   : light.type == scene::Light::Type::Point     ? LIGHT_POINT
                                                                                 : LIGHT_SPOT),
                             0.0f);
    }
    if (lights_.empty()) { // headlight: a white directional light from the eye
        data.lights[0].position = glm::vec4(0, 0, 1, 0);
        data.lights[0].color = glm::vec4(1.0f);
        count = 1;
    }
    data.counts.x = count;
}

void Renderer::updateMaterialData() {
    const glm::dmat4 viewInverse = glm::inverse(view_.view);
    const glm::dmat4 eyeToWorldRotation = glm::dmat4(glm::dmat3(viewInverse));
    for (int material = -1; material < int(scene_.materials.size()); ++material) {
        if (plan_.pipelineOf(material) < 0) continue;
        const scene::Material& m = scene::materialOf(scene_, material);
        GpuMaterialData data{};
        convertMaterial(m, data);
        if (m.texgen) {
            const auto& tg = *m.texgen;
            for (int c = 0; c < 4; ++c) {
                // GL 2.1 (2.12.4): the eye plane is stored as p M^-1, M the modelview when it was given.
                // "eye": M = identity. "world": M = the camera's view matrix, so p' = p V^-1.
                glm::dvec4 plane = tg.coords[c].plane;
                if (tg.coords[c].mode == scene::TexgenMode::EyeLinear && tg.eyePlaneSpace == scene::EyePlaneSpace::World)
                    plane = plane * viewInverse; // row vector times matrix
                data.texgenPlanes[c] = glm::vec4(plane);
            }
            glm::dmat4 textureMatrix = tg.textureMatrix;
            // Cube lookups in "world" space (the default) take the eye-space vectors to the world
            // first, T = textureMatrix * R_view^-1; "eye" is GL's own, T = textureMatrix.
            const bool cube =
                tg.source.kind == scene::TextureSourceKind::Cube ||
                (tg.source.kind == scene::TextureSourceKind::Generated && tg.source.generated == scene::GeneratedMap::CubeMap);
            if (cube && tg.cubeSpace == scene::CubeSpace::World) textureMatrix = textureMatrix * eyeToWorldRotation;
            data.textureMatrix = glm::mat4(textureMatrix);
        }
        std::memcpy(static_cast<char*>(materialBuffer_.mapped) + materialStride_ * VkDeviceSize(material + 1), &data,
                    sizeof(data));
    }
}

void Renderer::recordScene(VkCommandBuffer cmd) {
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
    const glm::vec4 clear = plan_.background.color; // the environment background covers it
    color.clearValue.color = {{clear.r, clear.g, clear.b, clear.a}};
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
    if (background_) background_->record(cmd, view_, {target_.width, target_.height});
    recordDraws(cmd, view_, frameSet_, pipelines_, {target_.width, target_.height}, {});
    vkCmdEndRendering(cmd);
    transitionImage(cmd, target_.color,
                    {VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, colorOut,
                     VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_ACCESS_2_TRANSFER_READ_BIT});
}

void Renderer::recordDraws(VkCommandBuffer cmd, const ViewSetup& view, VkDescriptorSet frameSet,
                           const std::vector<Unique<VkPipeline>>& pipelines, VkExtent2D extent, const DrawFilter& filter) {
    VkViewport viewport{0, 0, float(extent.width), float(extent.height), 0, 1};
    VkRect2D scissor{{0, 0}, extent};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    VkDeviceSize zeros[2] = {0, 0};
    VkBuffer vbs[2] = {gpuScene_->vertexBuffer(), gpuScene_->instanceBuffer()};
    vkCmdBindVertexBuffers(cmd, 0, 2, vbs, zeros);
    vkCmdBindIndexBuffer(cmd, gpuScene_->indexBuffer(), 0, VK_INDEX_TYPE_UINT32);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_, 0, 1, &frameSet, 0, nullptr);
    if (rayScene_) {
        VkDescriptorSet rt = rayScene_->set();
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_, 2, 1, &rt, 0, nullptr);
    }

    // Opaque and masked first, grouped by pipeline; blended last, back to front.
    struct Ordered {
        const DrawItem* item;
        double depth;
        bool blend;
        int pipeline;
    };
    std::vector<Ordered> order;
    order.reserve(gpuScene_->draws().size());
    for (const auto& d : gpuScene_->draws()) {
        if (filter.skipNode >= 0 && scene_.instances[size_t(d.instance)].node == filter.skipNode) continue;
        if (filter.skipEnvironmentMaps) {
            const auto& tg = scene::materialOf(scene_, d.material).texgen;
            if (tg && tg->source.kind == scene::TextureSourceKind::Generated &&
                (tg->source.generated == scene::GeneratedMap::SphereMap || tg->source.generated == scene::GeneratedMap::CubeMap))
                continue;
        }
        const int pipeline = plan_.pipelineOf(d.material);
        const bool blend = scene::materialOf(scene_, d.material).alphaMode == scene::AlphaMode::Blend;
        const glm::dvec4 eye =
            view.view * glm::dmat4(drawWorld(scene_.instances[size_t(d.instance)])) * glm::dvec4(glm::dvec3(d.localCenter), 1.0);
        order.push_back({&d, eye.z, blend, pipeline});
    }
    std::stable_sort(order.begin(), order.end(), [](const Ordered& a, const Ordered& b) {
        if (a.blend != b.blend) return !a.blend;
        if (a.blend) return a.depth < b.depth; // more negative z = farther
        return a.pipeline < b.pipeline;
    });
    int boundPipeline = -1, boundMaterial = -2;
    for (const auto& o : order) {
        const DrawItem& d = *o.item;
        if (o.pipeline != boundPipeline) {
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines[size_t(o.pipeline)]);
            boundPipeline = o.pipeline;
        }
        if (d.material != boundMaterial) {
            VkDescriptorSet set = materialSets_[size_t(d.material + 1)];
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_, 1, 1, &set, 0, nullptr);
            vkCmdSetCullMode(cmd, scene::materialOf(scene_, d.material).doubleSided ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT);
            boundMaterial = d.material;
        }
        GpuDrawData push{};
        const glm::dmat4 modelView = view.view * glm::dmat4(drawWorld(scene_.instances[size_t(d.instance)]));
        push.modelView = glm::mat4(modelView);
        push.normalMatrix = glm::mat4(glm::mat3(glm::transpose(glm::inverse(glm::dmat3(modelView)))));
        vkCmdPushConstants(cmd, pipelineLayout_, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(push), &push);
        vkCmdDrawIndexed(cmd, d.indexCount, d.instanceCount, d.firstIndex, d.vertexOffset, d.firstInstance);
    }
}

void Renderer::renderFrame() {
    const int64_t allocatedBefore = ctx_.allocatedBytes();
    updateFrameData();
    updateMaterialData();
    if (rayScene_) rayScene_->update(view_, lights_);
    std::vector<PassTiming> passes;
    const auto wallStart = Clock::now();
    uint32_t interval = 0;
    runner_.run([&](VkCommandBuffer cmd) {
        timer_.reset(cmd);
        if (sceneCube_) sceneCube_->record(cmd, lights_, timer_, interval, passes);
        if (maps_) maps_->record(cmd, view_, lights_, timer_, interval, passes);
        timer_.begin(cmd, interval);
        recordScene(cmd);
        timer_.end(cmd, interval);
        passes.push_back({"scene", "graphics", 0});
        interval++;
    });
    const double wallMs = msSince(wallStart);
    for (uint32_t i = 0; i < passes.size(); ++i) {
        const double ms = timer_.ms(i);
        passes[i].ms = ms >= 0 ? ms : wallMs / double(passes.size());
    }
    if (maps_) maps_->noteTimings(passes);
    lastPasses_ = std::move(passes);
    if (counters_.frames > 0 && ctx_.allocatedBytes() != allocatedBefore) counters_.steadyStateAllocations++;
    counters_.frames++;
}

Rgba8Image Renderer::readRgba8() {
    if (options_.floatTarget) throw DeviceError("readRgba8: the target is a float target");
    Rgba8Image out;
    out.width = target_.width;
    out.height = target_.height;
    out.pixels = readImage(runner_, target_.color, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    return out;
}

RgbaFloatImage Renderer::readFloat() {
    if (!options_.floatTarget) throw DeviceError("readFloat: the target is not a float target");
    const auto bytes = readImage(runner_, target_.color, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    RgbaFloatImage out;
    out.width = target_.width;
    out.height = target_.height;
    out.pixels.resize(bytes.size() / sizeof(float));
    std::memcpy(out.pixels.data(), bytes.data(), bytes.size());
    return out;
}

nlohmann::json Renderer::mapsJson() const { return maps_ ? maps_->toJson() : nlohmann::json::array(); }

nlohmann::json Renderer::geometryJson() const {
    nlohmann::json j;
    j["mesh_instances"] = scene_.instances.size();
    j["draws_per_pass"] = gpuScene_->draws().size();
    j["instanced_draws"] = gpuScene_->instancedDraws();
    j["instances_in_instanced_draws"] = gpuScene_->instancesInInstancedDraws();
    return j;
}

nlohmann::json Renderer::memoryJson() const {
    nlohmann::json j;
    j["target_bytes"] = target_.bytes();
    j["texture_bytes"] = gpuScene_->textureBytes();
    j["device_allocated_bytes"] = ctx_.allocatedBytes();
    j["device_peak_bytes"] = ctx_.peakAllocatedBytes();
    return j;
}

} // namespace obscura
