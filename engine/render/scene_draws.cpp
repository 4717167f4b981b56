#include "render/scene_draws.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "raytrace/ray_scene.h"
#include "render/maps/map_kind.h"
#include "render/normal_matrix.h"
#include "vk/pipelines.h"

namespace obscura {
namespace {

// A light's direction as a unit vector; a zero one (no direction) stays zero instead of NaN,
// so the shaders' cosines with it are 0.
glm::vec3 unitOrZero(const glm::dvec3& v) {
    const glm::vec3 f(v);
    return glm::dot(f, f) > 0.0f ? glm::normalize(f) : glm::vec3(0.0f);
}

} // namespace

FrameUniforms::FrameUniforms(VulkanContext& ctx, VkDescriptorSetLayout frameLayout) {
    buffer_ = createBuffer(ctx, sizeof(GpuFrameData), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, MemoryUse::HostVisible);
    set_ = allocateDescriptorSet(ctx, frameLayout, {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1}});
    writeBufferDescriptor(ctx, set_, BINDING_FRAME_UNIFORMS, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, buffer_.buffer, 0,
                          sizeof(GpuFrameData));
}

void FrameUniforms::write(const GpuFrameData& data) { std::memcpy(buffer_.mapped, &data, sizeof(data)); }

SceneDraws::SceneDraws(VulkanContext& ctx, ShaderCompiler& compiler, const scene::Scene& scene, const RenderPlan& plan,
                       GpuScene& gpuScene, const raytrace::RayScene* rayScene, const MapPasses* maps)
    : ctx_(ctx), compiler_(compiler), scene_(scene), plan_(plan), gpuScene_(gpuScene), rayScene_(rayScene),
      frameLayout_(createDescriptorSetLayout(ctx, {{BINDING_FRAME_UNIFORMS, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                                                    VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT}})),
      materials_(ctx, scene, plan, gpuScene, maps) {
    std::vector<VkDescriptorSetLayout> sets{frameLayout_, materials_.layout()};
    if (rayScene_) sets.push_back(rayScene_->layout()); // set 2: the BVH (shaders/raytrace.glsl)
    pipelineLayout_ = createPipelineLayout(ctx_, sets, sizeof(GpuDrawData), VK_SHADER_STAGE_VERTEX_BIT);
}

MeshPipelines SceneDraws::createPipelines(const DrawTargetFormat& format) {
    // SPIR-V first (the compiler and its cache are single-threaded), then every pipeline at once.
    std::vector<std::vector<uint32_t>> spirv; // vertex and fragment modules of pipeline i at 2i, 2i + 1
    std::vector<GraphicsPipelineDesc> descs;
    for (const auto& planned : plan_.pipelines) {
        spirv.push_back(compiler_.compile(ShaderStage::Vertex, "mesh.vert", planned.defines));
        spirv.push_back(compiler_.compile(ShaderStage::Fragment, "mesh.frag", planned.defines));
        GraphicsPipelineDesc desc;
        desc.vertexBindings = {{0, sizeof(scene::Vertex), VK_VERTEX_INPUT_RATE_VERTEX},
                               {1, sizeof(GpuInstance), VK_VERTEX_INPUT_RATE_INSTANCE}};
        desc.vertexAttributes = {
            {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(scene::Vertex, position)},
            {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(scene::Vertex, normal)},
            {2, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(scene::Vertex, uv0)},
            {3, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(scene::Vertex, color)},
            {4, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(scene::Vertex, tangent)},
        };
        if (planned.features.instanced) // GpuInstance: local (4 columns), then the normal matrix's 3
            for (uint32_t c = 0; c < 7; ++c)
                desc.vertexAttributes.push_back({5 + c, 1, VK_FORMAT_R32G32B32A32_SFLOAT, uint32_t(c * sizeof(glm::vec4))});
        else // no per-instance attributes: nothing for the vertex stage to fetch per instance
            desc.vertexBindings.pop_back();
        desc.layout = pipelineLayout_;
        desc.colorFormat = format.color;
        desc.depthFormat = format.depth;
        desc.samples = format.samples;
        desc.cullMode = VK_CULL_MODE_BACK_BIT; // dynamic: double-sided materials draw with none
        desc.dynamicCullMode = true;
        // glTF fronts are counter-clockwise. Vulkan's front-face test works in framebuffer
        // coordinates (y down) and the projection's Y flip mirrors the image into them, so the
        // two flips cancel and counter-clockwise stays front (checked by the winding test).
        desc.frontFace = format.mirroredView ? VK_FRONT_FACE_CLOCKWISE : VK_FRONT_FACE_COUNTER_CLOCKWISE;
        const bool blend = planned.features.alphaMode == scene::AlphaMode::Blend;
        desc.depthWrite = !blend;
        desc.alphaBlend = blend;
        descs.push_back(std::move(desc));
    }
    for (size_t i = 0; i < descs.size(); ++i) {
        descs[i].vertexSpirv = &spirv[2 * i];
        descs[i].fragmentSpirv = &spirv[2 * i + 1];
    }
    MeshPipelines out = createGraphicsPipelines(ctx_, descs);
    pipelinesCreated_ += uint32_t(out.size());
    return out;
}

GpuFrameData SceneDraws::frameData(const ViewSetup& view, const std::vector<scene::Light>& lights) {
    GpuFrameData data{};
    data.projection = view.projection;
    data.viewInverse = glm::mat4(glm::inverse(view.view));
    data.ambientLight = glm::vec4(0.1f, 0.1f, 0.1f, 0.0f);
    const glm::dmat3 rotation(view.view);
    int count = 0;
    for (const auto& light : lights) {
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
    if (lights.empty()) { // headlight: a white directional light from the eye
        data.lights[0].position = glm::vec4(0, 0, 1, 0);
        data.lights[0].color = glm::vec4(1.0f);
        count = 1;
    }
    data.counts.x = count;
    return data;
}

bool boxOutsideFrustum(const glm::dmat4& toClip, const glm::vec3& boxMin, const glm::vec3& boxMax) {
    // Clip space: -w <= x, y <= w and 0 <= z <= w. Linear in the homogeneous corner, so the test
    // holds for corners behind the eye (w < 0) too.
    glm::dvec4 corners[8];
    for (int c = 0; c < 8; ++c)
        corners[c] =
            toClip * glm::dvec4((c & 1) ? boxMax.x : boxMin.x, (c & 2) ? boxMax.y : boxMin.y, (c & 4) ? boxMax.z : boxMin.z, 1.0);
    auto allOutside = [&](auto outside) {
        for (const auto& p : corners)
            if (!outside(p)) return false;
        return true;
    };
    return allOutside([](const glm::dvec4& p) { return p.x < -p.w; }) ||
           allOutside([](const glm::dvec4& p) { return p.x > p.w; }) ||
           allOutside([](const glm::dvec4& p) { return p.y < -p.w; }) ||
           allOutside([](const glm::dvec4& p) { return p.y > p.w; }) ||
           allOutside([](const glm::dvec4& p) { return p.z < 0.0; }) || allOutside([](const glm::dvec4& p) { return p.z > p.w; });
}

std::vector<OrderedDraw> orderDraws(const scene::Scene& scene, const RenderPlan& plan, const std::vector<DrawItem>& draws,
                                    const ViewSetup& view, const DrawFilter& filter) {
    std::vector<OrderedDraw> order;
    order.reserve(draws.size());
    for (const auto& d : draws) {
        if (filter.skipNode >= 0 && scene.instances[size_t(d.instance)].node == filter.skipNode) continue;
        if (filter.skipEnvironmentMaps) {
            const auto& tg = scene::materialOf(scene, d.material).texgen;
            const MapKind* built = tg ? builtMapKindOf(tg->source) : nullptr;
            if (built && built->samplesEnvironment) continue;
            // The pbr mode's image-based light is filtered from the environment too.
            if (plan.pipelines[size_t(plan.pipelineOf(d.material))].features.pbr) continue;
        }
        const int pipeline = plan.pipelineOf(d.material);
        const bool blend = scene::materialOf(scene, d.material).alphaMode == scene::AlphaMode::Blend;
        if (blend ? filter.groups == DrawGroups::Opaque : filter.groups == DrawGroups::Blended) continue;
        const glm::dmat4 modelView = view.view * glm::dmat4(drawWorld(scene.instances[size_t(d.instance)]));
        if (filter.ordering.cullOutsideView &&
            boxOutsideFrustum(glm::dmat4(view.projection) * modelView, d.boundsMin, d.boundsMax))
            continue;
        const glm::dvec4 eye = modelView * glm::dvec4(glm::dvec3(d.localCenter), 1.0);
        order.push_back({&d, eye.z, blend, pipeline});
    }
    // Opaque and masked first, front to back (the depth test then rejects the fragments they
    // hide before those run their shader; equal depths grouped by pipeline); blended last, back
    // to front. Stable: equal keys keep the scene's order.
    const DrawOrdering ordering = filter.ordering;
    std::stable_sort(order.begin(), order.end(), [ordering](const OrderedDraw& a, const OrderedDraw& b) {
        if (a.blend != b.blend) return !a.blend;
        if (a.blend) return a.depth < b.depth; // back to front
        if (ordering.byPipeline && a.pipeline != b.pipeline) return a.pipeline < b.pipeline;
        if (!ordering.frontToBack) return false;          // the scene's order
        if (a.depth != b.depth) return a.depth > b.depth; // front to back
        return a.pipeline < b.pipeline;
    });
    return order;
}

void SceneDraws::record(VkCommandBuffer cmd, const ViewSetup& view, VkDescriptorSet frameSet, const MeshPipelines& pipelines,
                        VkExtent2D extent, const DrawFilter& filter) const {
    const std::vector<OrderedDraw> order = orderDraws(scene_, plan_, gpuScene_.draws(), view, filter);
    if (order.empty()) return;

    VkViewport viewport{0, 0, float(extent.width), float(extent.height), 0, 1};
    VkRect2D scissor{{0, 0}, extent};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    VkDeviceSize zeros[2] = {0, 0};
    VkBuffer vbs[2] = {gpuScene_.vertexBuffer(), gpuScene_.instanceBuffer()};
    vkCmdBindVertexBuffers(cmd, 0, 2, vbs, zeros);
    vkCmdBindIndexBuffer(cmd, gpuScene_.indexBuffer(), 0, VK_INDEX_TYPE_UINT32);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_, 0, 1, &frameSet, 0, nullptr);
    if (rayScene_) {
        VkDescriptorSet rt = rayScene_->set();
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_, 2, 1, &rt, 0, nullptr);
    }
    int boundPipeline = -1, boundMaterial = -2;
    for (const auto& o : order) {
        const DrawItem& d = *o.item;
        if (o.pipeline != boundPipeline) {
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines[size_t(o.pipeline)]);
            boundPipeline = o.pipeline;
        }
        if (d.material != boundMaterial) {
            VkDescriptorSet set = materials_.set(d.material);
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_, 1, 1, &set, 0, nullptr);
            vkCmdSetCullMode(cmd, scene::materialOf(scene_, d.material).doubleSided ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT);
            boundMaterial = d.material;
        }
        GpuDrawData push{};
        const glm::dmat4 modelView = view.view * glm::dmat4(drawWorld(scene_.instances[size_t(d.instance)]));
        push.modelView = glm::mat4(modelView);
        push.normalMatrix = glm::mat4(glm::mat3(normalMatrixOf(glm::dmat3(modelView))));
        vkCmdPushConstants(cmd, pipelineLayout_, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(push), &push);
        vkCmdDrawIndexed(cmd, d.indexCount, d.instanceCount, d.firstIndex, d.vertexOffset, d.firstInstance);
    }
}

} // namespace obscura
