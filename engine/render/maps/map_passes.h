#pragma once
// The compute passes that build the generated maps a render plan asks for (sphere map, cube
// map, Phong map, contouring stripes, texture-shading tables), each only when some material
// samples it, rebuilt only when its inputs (view rotation, first light) change.
#include <filesystem>
#include <map>
#include <memory>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "render/camera.h"
#include "render/maps/map_kind.h"
#include "render/maps/environment_source.h"
#include "render/render_plan.h"
#include "scene/scene.h"
#include "vk/commands.h"
#include "vk/resources.h"
#include "vk/shader_compiler.h"

namespace obscura {

class GpuScene;
class MipDownsampler;
class SceneCubePass;
struct PassTiming;

class MapPasses {
public:
    MapPasses(VulkanContext& ctx, ShaderCompiler& compiler, CommandRunner& runner, GpuScene& gpuScene, const scene::Scene& scene,
              const RenderPlan& plan, const SceneCubePass* sceneCube = nullptr);
    ~MapPasses();

    // Records the builds of every map whose inputs changed since it was last built; each
    // build is one timed pass appended to `passes` (timer interval `interval`++).
    void record(VkCommandBuffer cmd, const ViewSetup& view, const std::vector<scene::Light>& lights, GpuTimer& timer,
                uint32_t& interval, std::vector<PassTiming>& passes);
    void noteTimings(const std::vector<PassTiming>& passes);
    // Marks every map and table stale, so the next frame rebuilds them (the bench times builds).
    void invalidate();

    const Image& image(scene::GeneratedMap kind) const;
    VkSampler sampler(scene::GeneratedMap kind) const;
    // The texture-shading table plan.shadingTables[index] (clamp-to-edge, linear).
    const Image& shadingTableImage(int index) const;
    VkSampler shadingTableSampler(int index) const;
    nlohmann::json toJson() const;
    // Texels of one mip level of one layer of a map image, as linear floats (row 0 first, RGBA).
    std::vector<float> readTexels(const Image& image, uint32_t layer, uint32_t mip = 0);
    // Writes every map as DIR/<name>.png (cube maps as <name>_px.png ... _nz.png; float maps
    // also as .hdr), in the texel layout they are sampled in.
    void dump(const std::filesystem::path& dir, ColorMode color);

private:
    struct MapBuild; // one map or table: its request, image, pipeline and what it was last built from
    void createImage(ShaderCompiler& compiler, MapBuild& map);
    void findInput(MapBuild& map) const;
    void writeDescriptorSets(GpuScene& gpuScene, MapBuild& map);
    std::vector<uint32_t> compileShader(ShaderCompiler& compiler, const MapBuild& map) const;
    void recordEachLevel(VkCommandBuffer cmd, MapBuild& map, MapBuildInputs inputs);
    VulkanContext& ctx_;
    CommandRunner& runner_;
    const scene::Scene& scene_;
    std::vector<std::unique_ptr<MapBuild>> maps_;
    std::unique_ptr<MipDownsampler> downsampler_; // after maps_: its views go before the images
    Unique<VkDescriptorSetLayout> setLayout_;
    Unique<VkPipelineLayout> pipelineLayout_;
    EnvironmentSource environment_; // what the sphere and cube maps are built from
    glm::vec3 sunDirection_{0};
    const SceneCubePass* sceneCube_ = nullptr; // the environment source "scene": maps follow its rebuilds
};

// The direction of the analytic sky's sun: the reverse of the first directional light's
// direction, else normalize(0.4, 0.6, -0.7) (docs/scene-format.md).
glm::vec3 skySunDirection(const scene::Scene& scene);
// The unit direction from the eye towards the first light, in eye space (directional: towards
// it; no light: the headlight (0, 0, 1)): what the Phong map is built for.
glm::dvec3 eyeLightDirection(const ViewSetup& view, const std::vector<scene::Light>& lights);

} // namespace obscura
