#pragma once
// The render plan: derived from the scene alone, it says which shader variants, maps and
// passes exist. It is the one place that decides the work; the renderer only executes it.
// A new effect declares here what it needs (its defines, maps and passes).
#include <array>
#include <compare>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "scene/scene.h"
#include "vk/shader_compiler.h"

namespace obscura {

enum class ColorMode { Srgb, Legacy };

struct PlanOptions {
    ColorMode color = ColorMode::Srgb;
    uint32_t samples = 1; // MSAA
};

// What one material needs. Two materials with equal features share one pipeline.
struct MaterialFeatures {
    bool lit = true;
    bool baseColorTexture = false;
    scene::AlphaMode alphaMode = scene::AlphaMode::Opaque;
    bool texgen = false;
    std::array<scene::TexgenMode, 4> texgenModes{};
    bool effectCube = false;
    scene::Combine combine = scene::Combine::Modulate;

    auto operator<=>(const MaterialFeatures&) const = default;
    ShaderDefines defines() const;
    std::string name() const;
};

struct PlannedPipeline {
    std::string name;
    MaterialFeatures features;
    ShaderDefines defines;
    std::vector<int> materials; // material indices drawn with it (-1: glTF default material)
};

struct PlannedMap {
    scene::GeneratedMap kind = scene::GeneratedMap::SphereMap;
    uint32_t size = 256;
    scene::MapFormat format = scene::MapFormat::RGBA16F;
    int samples = 1;
    bool viewDependent = false;  // rebuilt when the camera turns
    bool lightDependent = false; // rebuilt when the first light changes
    std::vector<int> materials;  // who samples it
    std::string name() const { return scene::toString(kind); }
};

struct PlannedPass {
    std::string name;
    std::string kind; // "compute" or "graphics"
};

struct RenderPlan {
    PlanOptions options;
    std::vector<PlannedPipeline> pipelines;
    std::vector<int> materialPipeline; // indexed by material + 1 (slot 0: the default material); -1 unused
    std::vector<PlannedMap> maps;
    std::vector<PlannedPass> passes;

    int pipelineOf(int material) const { return materialPipeline[size_t(material + 1)]; }
    const PlannedMap* findMap(scene::GeneratedMap kind) const;
    std::string describe() const;
    nlohmann::json toJson() const;
};

// Throws InputError for combinations the renderer does not support.
RenderPlan buildRenderPlan(const scene::Scene& scene, const PlanOptions& options);

} // namespace obscura
