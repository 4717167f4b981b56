#include "render/material_bindings.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "render/maps/map_kind.h"
#include "render/maps/map_passes.h"
#include "vk/pipelines.h"

namespace obscura {
using scene::GeneratedMap;
namespace {

// glTF metallic-roughness onto the GL lighting equation (docs/lighting.md):
// kd = base (1 - metallic), ks = mix(0.04, base, metallic), n = 2 / alpha^2 - 2 with
// alpha = roughness^2 (the Blinn-Phong exponent matching a Beckmann lobe), clamped to [1, 10^4].
void convertMaterial(const scene::Material& m, GpuMaterialData& out) {
    const glm::vec3 base(m.baseColorFactor);
    out.baseColorFactor = m.baseColorFactor;
    out.emissiveAlphaCutoff = glm::vec4(m.emissive(), m.alphaCutoff); // KHR_materials_emissive_strength folded in
    out.metallicRoughness = glm::vec4(m.metallic, m.roughness, m.occlusionStrength, 0.0f);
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

constexpr VkImageLayout kReadOnly = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
constexpr VkDescriptorType kSampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
// Every sampled binding of set 1; lavapipe reads each, so a variant that samples none of them
// still gets the placeholder.
constexpr uint32_t kSampledBindings[] = {BINDING_BASE_COLOR_TEXTURE,
                                         BINDING_EFFECT_TEXTURE,
                                         BINDING_DETAIL_TEXTURE,
                                         BINDING_SHADING_TABLE,
                                         BINDING_METALLIC_ROUGHNESS_TEXTURE,
                                         BINDING_OCCLUSION_TEXTURE,
                                         BINDING_EMISSIVE_TEXTURE,
                                         BINDING_SPECULAR_ENVIRONMENT,
                                         BINDING_IRRADIANCE,
                                         BINDING_BRDF_TABLE};

// Whether the material's pipeline samples its texgen texture (a ConstantColor plan, the
// bench's floor, samples nothing).
bool samplesTexgenTexture(const RenderPlan& plan, const scene::Material& m, int material) {
    return m.texgen && plan.pipelines[size_t(plan.pipelineOf(material))].features.texgen;
}

} // namespace

MaterialBindings::MaterialBindings(VulkanContext& ctx, const scene::Scene& scene, const RenderPlan& plan, GpuScene& gpuScene)
    : ctx_(ctx), scene_(scene), plan_(plan) {
    const VkShaderStageFlags vf = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    layout_ = createDescriptorSetLayout(ctx, {{BINDING_MATERIAL_UNIFORMS, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, vf},
                                              {BINDING_BASE_COLOR_TEXTURE, kSampled, vf},
                                              {BINDING_EFFECT_TEXTURE, kSampled, vf},
                                              {BINDING_DETAIL_TEXTURE, kSampled, vf},
                                              {BINDING_SHADING_TABLE, kSampled, vf},
                                              {BINDING_METALLIC_ROUGHNESS_TEXTURE, kSampled, vf},
                                              {BINDING_OCCLUSION_TEXTURE, kSampled, vf},
                                              {BINDING_EMISSIVE_TEXTURE, kSampled, vf},
                                              {BINDING_SPECULAR_ENVIRONMENT, kSampled, vf},
                                              {BINDING_IRRADIANCE, kSampled, vf},
                                              {BINDING_BRDF_TABLE, kSampled, vf}});
    const uint32_t materialSlots = uint32_t(scene.materials.size() + 1);
    const VkDeviceSize align = std::max<VkDeviceSize>(ctx.limits().minUniformBufferOffsetAlignment, 16);
    stride_ = (sizeof(GpuMaterialData) + align - 1) / align * align;
    buffer_ = createBuffer(ctx, stride_ * materialSlots, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, MemoryUse::HostVisible);
    sets_.resize(materialSlots);
    for (int material = -1; material < int(scene.materials.size()); ++material) {
        if (plan.pipelineOf(material) < 0) continue; // not drawn: no descriptor set
        const scene::Material& m = scene::materialOf(scene, material);
        sets_[size_t(material + 1)] = allocateDescriptorSet(
            ctx, layout_, {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1}, {kSampled, uint32_t(std::size(kSampledBindings))}});
        setsAllocated_++;
        const VkDescriptorSet set = sets_[size_t(material + 1)];
        for (uint32_t binding : kSampledBindings)
            writeImageDescriptor(ctx, set, binding, kSampled, gpuScene.placeholder().view, gpuScene.placeholderSampler(),
                                 kReadOnly);
        writeBufferDescriptor(ctx, set, BINDING_MATERIAL_UNIFORMS, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, buffer_.buffer,
                              stride_ * VkDeviceSize(material + 1), sizeof(GpuMaterialData));
        if (m.baseColorTexture) {
            const scene::Texture& t = scene.textures[size_t(m.baseColorTexture.texture)];
            writeImageDescriptor(ctx, set, BINDING_BASE_COLOR_TEXTURE, kSampled, gpuScene.texture2D(t.image, true).view,
                                 gpuScene.sampler(t.sampler), kReadOnly);
        }
        const PlannedPipeline& pipeline = plan.pipelines[size_t(plan.pipelineOf(material))];
        auto bindTexture = [&](uint32_t binding, const scene::TextureRef& ref, bool srgb) {
            const scene::Texture& t = scene.textures[size_t(ref.texture)];
            writeImageDescriptor(ctx, set, binding, kSampled, gpuScene.texture2D(t.image, srgb).view, gpuScene.sampler(t.sampler),
                                 kReadOnly);
        };
        if (pipeline.features.metallicRoughnessTexture)
            bindTexture(BINDING_METALLIC_ROUGHNESS_TEXTURE, m.metallicRoughnessTexture, false);
        if (pipeline.features.occlusionTexture) bindTexture(BINDING_OCCLUSION_TEXTURE, m.occlusionTexture, false);
        if (pipeline.features.emissiveTexture) bindTexture(BINDING_EMISSIVE_TEXTURE, m.emissiveTexture, true);
        if (m.bump) {
            const scene::Texture& t = scene.textures[size_t(m.bump->heightTexture)];
            writeImageDescriptor(ctx, set, BINDING_DETAIL_TEXTURE, kSampled, gpuScene.texture2D(t.image, false).view,
                                 gpuScene.sampler(t.sampler), kReadOnly);
        } else if (m.normalTexture) {
            const scene::Texture& t = scene.textures[size_t(m.normalTexture.texture)];
            writeImageDescriptor(ctx, set, BINDING_DETAIL_TEXTURE, kSampled, gpuScene.texture2D(t.image, false).view,
                                 gpuScene.sampler(t.sampler), kReadOnly);
        }
        if (!samplesTexgenTexture(plan, m, material)) continue;
        const auto& src = m.texgen->source;
        if (src.kind == scene::TextureSourceKind::Texture2D) {
            const scene::Texture& t = scene.textures[size_t(src.texture)];
            writeImageDescriptor(ctx, set, BINDING_EFFECT_TEXTURE, kSampled, gpuScene.texture2D(t.image, true).view,
                                 gpuScene.sampler(t.sampler), kReadOnly);
        } else if (src.kind == scene::TextureSourceKind::Cube) {
            const std::string where = "materials[" + std::to_string(material) + "].extensions.OBSCURA_texgen";
            writeImageDescriptor(ctx, set, BINDING_EFFECT_TEXTURE, kSampled, gpuScene.cubeTexture(src.faces, true, where).view,
                                 src.cubeSampler >= 0 ? gpuScene.sampler(src.cubeSampler) : gpuScene.cubeSampler(), kReadOnly);
        }
    }
}

void MaterialBindings::bindGeneratedMaps(const MapPasses& maps) {
    for (int material = -1; material < int(scene_.materials.size()); ++material) {
        const VkDescriptorSet set = sets_[size_t(material + 1)];
        if (set == VK_NULL_HANDLE) continue;
        if (const int table = plan_.shadingTableOf(material); table >= 0)
            writeImageDescriptor(ctx_, set, BINDING_SHADING_TABLE, kSampled, maps.shadingTableImage(table).view,
                                 maps.shadingTableSampler(table), kReadOnly);
        if (plan_.pipelines[size_t(plan_.pipelineOf(material))].features.pbr) {
            const std::pair<uint32_t, GeneratedMap> imageBasedLight[] = {
                {BINDING_SPECULAR_ENVIRONMENT, GeneratedMap::SpecularEnvironment},
                {BINDING_IRRADIANCE, GeneratedMap::Irradiance},
                {BINDING_BRDF_TABLE, GeneratedMap::BrdfTable}};
            for (const auto& [binding, kind] : imageBasedLight)
                writeImageDescriptor(ctx_, set, binding, kSampled, maps.image(kind).view, maps.sampler(kind), kReadOnly);
        }
        const scene::Material& m = scene::materialOf(scene_, material);
        if (!samplesTexgenTexture(plan_, m, material)) continue;
        const auto& src = m.texgen->source;
        if (builtMapKindOf(src)) // a ray-traced source is traced per pixel: no map
            writeImageDescriptor(ctx_, set, BINDING_EFFECT_TEXTURE, kSampled, maps.image(src.generated).view,
                                 maps.sampler(src.generated), kReadOnly);
    }
}

void MaterialBindings::update(const ViewSetup& view) {
    const glm::dmat4 viewInverse = glm::inverse(view.view);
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
            const MapKind* built = builtMapKindOf(tg.source);
            const bool cube = tg.source.kind == scene::TextureSourceKind::Cube || (built && built->shape == MapKind::Shape::Cube);
            if (cube && tg.cubeSpace == scene::CubeSpace::World) textureMatrix = textureMatrix * eyeToWorldRotation;
            data.textureMatrix = glm::mat4(textureMatrix);
        }
        std::memcpy(static_cast<char*>(buffer_.mapped) + stride_ * VkDeviceSize(material + 1), &data, sizeof(data));
    }
}

} // namespace obscura
