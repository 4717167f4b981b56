#include "render/material_bindings.h"

#include <algorithm>
#include <cstring>
#include <map>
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

// What each sampled binding of one material's set shows: what the material samples there, else
// the placeholder (lavapipe reads every descriptor).
class MaterialBindings::SampledImages {
public:
    explicit SampledImages(GpuScene& gpuScene) : placeholder_{gpuScene.placeholder().view, gpuScene.placeholderSampler()} {}
    void set(uint32_t binding, VkImageView view, VkSampler sampler) { images_[binding] = {view, sampler}; }
    std::pair<VkImageView, VkSampler> of(uint32_t binding) const {
        const auto it = images_.find(binding);
        return it == images_.end() ? placeholder_ : it->second;
    }

private:
    std::pair<VkImageView, VkSampler> placeholder_;
    std::map<uint32_t, std::pair<VkImageView, VkSampler>> images_;
};

MaterialBindings::MaterialBindings(VulkanContext& ctx, const scene::Scene& scene, const RenderPlan& plan, GpuScene& gpuScene,
                                   const MapPasses* maps)
    : ctx_(ctx), scene_(scene), plan_(plan) {
    const VkShaderStageFlags vf = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    std::vector<DescriptorBinding> bindings{{BINDING_MATERIAL_UNIFORMS, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, vf}};
    for (uint32_t binding : kSampledBindings) bindings.push_back({binding, kSampled, vf});
    layout_ = createDescriptorSetLayout(ctx, bindings);
    const uint32_t materialSlots = uint32_t(scene.materials.size() + 1);
    const VkDeviceSize align = std::max<VkDeviceSize>(ctx.limits().minUniformBufferOffsetAlignment, 16);
    stride_ = (sizeof(GpuMaterialData) + align - 1) / align * align;
    buffer_ = createBuffer(ctx, stride_ * materialSlots, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, MemoryUse::HostVisible);
    sets_.resize(materialSlots);
    for (int material = -1; material < int(scene.materials.size()); ++material) {
        if (plan.pipelineOf(material) < 0) continue; // not drawn: no descriptor set
        sets_[size_t(material + 1)] = allocateDescriptorSet(
            ctx, layout_, {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1}, {kSampled, uint32_t(std::size(kSampledBindings))}});
        setsAllocated_++;
        const VkDescriptorSet set = sets_[size_t(material + 1)];
        writeBufferDescriptor(ctx, set, BINDING_MATERIAL_UNIFORMS, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, buffer_.buffer,
                              stride_ * VkDeviceSize(material + 1), sizeof(GpuMaterialData));
        SampledImages images(gpuScene);
        sceneTexturesOf(material, gpuScene, images);
        if (maps) generatedMapsOf(material, *maps, images);
        for (uint32_t binding : kSampledBindings) {
            const auto& [view, sampler] = images.of(binding);
            writeImageDescriptor(ctx, set, binding, kSampled, view, sampler, kReadOnly);
        }
    }
}

// The scene's textures the material samples: base colour, metallic-roughness, occlusion and
// emissive where its pipeline reads them, the bump's height or the normal texture, and the
// texgen texture or cube.
void MaterialBindings::sceneTexturesOf(int material, GpuScene& gpuScene, SampledImages& images) const {
    const scene::Material& m = scene::materialOf(scene_, material);
    auto texture = [&](uint32_t binding, int index, bool srgb) {
        const scene::Texture& t = scene_.textures[size_t(index)];
        images.set(binding, gpuScene.texture2D(t.image, srgb).view, gpuScene.sampler(t.sampler));
    };
    if (m.baseColorTexture) texture(BINDING_BASE_COLOR_TEXTURE, m.baseColorTexture.texture, true);
    const PlannedPipeline& pipeline = plan_.pipelines[size_t(plan_.pipelineOf(material))];
    if (pipeline.features.metallicRoughnessTexture)
        texture(BINDING_METALLIC_ROUGHNESS_TEXTURE, m.metallicRoughnessTexture.texture, false);
    if (pipeline.features.occlusionTexture) texture(BINDING_OCCLUSION_TEXTURE, m.occlusionTexture.texture, false);
    if (pipeline.features.emissiveTexture) texture(BINDING_EMISSIVE_TEXTURE, m.emissiveTexture.texture, true);
    if (m.bump)
        texture(BINDING_DETAIL_TEXTURE, m.bump->heightTexture, false);
    else if (m.normalTexture)
        texture(BINDING_DETAIL_TEXTURE, m.normalTexture.texture, false);
    if (!samplesTexgenTexture(plan_, m, material)) return;
    const auto& src = m.texgen->source;
    if (src.kind == scene::TextureSourceKind::Texture2D) {
        texture(BINDING_EFFECT_TEXTURE, src.texture, true);
    } else if (src.kind == scene::TextureSourceKind::Cube) {
        const std::string where = "materials[" + std::to_string(material) + "].extensions.OBSCURA_texgen";
        images.set(BINDING_EFFECT_TEXTURE, gpuScene.cubeTexture(src.faces, true, where).view,
                   src.cubeSampler >= 0 ? gpuScene.sampler(src.cubeSampler) : gpuScene.cubeSampler());
    }
}

// What compute passes build for the material: its texture-shading table, the pbr mode's
// image-based light, and the generated map its texgen samples.
void MaterialBindings::generatedMapsOf(int material, const MapPasses& maps, SampledImages& images) const {
    if (const int table = plan_.shadingTableOf(material); table >= 0)
        images.set(BINDING_SHADING_TABLE, maps.shadingTableImage(table).view, maps.shadingTableSampler(table));
    if (plan_.pipelines[size_t(plan_.pipelineOf(material))].features.pbr) {
        const std::pair<uint32_t, GeneratedMap> imageBasedLight[] = {
            {BINDING_SPECULAR_ENVIRONMENT, GeneratedMap::SpecularEnvironment},
            {BINDING_IRRADIANCE, GeneratedMap::Irradiance},
            {BINDING_BRDF_TABLE, GeneratedMap::BrdfTable}};
        for (const auto& [binding, kind] : imageBasedLight) images.set(binding, maps.image(kind).view, maps.sampler(kind));
    }
    const scene::Material& m = scene::materialOf(scene_, material);
    if (!samplesTexgenTexture(plan_, m, material)) return;
    const auto& src = m.texgen->source;
    if (builtMapKindOf(src)) images.set(BINDING_EFFECT_TEXTURE, maps.image(src.generated).view, maps.sampler(src.generated));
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
