#include "render/maps/map_passes.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <glm/gtc/packing.hpp>
#include <nlohmann/json.hpp>

#include "image/image_io.h"
#include "image/srgb.h"
#include "render/gpu_scene.h"
#include "render/gpu_types.h"
#include "render/maps/map_kind.h"
#include "render/maps/environment_source.h"
#include "render/maps/mip_downsampler.h"
#include "render/maps/scene_cube_pass.h"
#include "render/pass_timing.h"
#include "util/error.h"
#include "vk/pipelines.h"

namespace obscura {
using scene::GeneratedMap;
using scene::MapFormat;

namespace {

VkFormat vulkanFormat(MapFormat f) {
    switch (f) {
    case MapFormat::RGBA8: return VK_FORMAT_R8G8B8A8_UNORM;
    case MapFormat::RGBA16F: return VK_FORMAT_R16G16B16A16_SFLOAT;
    case MapFormat::RGBA32F: return VK_FORMAT_R32G32B32A32_SFLOAT;
    }
    return VK_FORMAT_R16G16B16A16_SFLOAT;
}

// The GLSL image format qualifier: the contract's format names are GLSL's.
const char* glslFormat(MapFormat f) { return scene::toString(f); }

// What one build is asked for: a map of the plan, or one of its texture-shading tables (a kind
// of its own, shading_table.cpp, built once per table).
struct MapRequest {
    const MapKind* kind = nullptr;
    std::string name;
    std::optional<GeneratedMap> generated; // unset: the texture-shading table plan.shadingTables[tableIndex]
    int tableIndex = -1;
    uint32_t size = 0;
    MapFormat format = MapFormat::RGBA16F;
    int samples = 1;
    uint32_t levels = 0; // kinds built a level at a time: the levels built (0: the whole chain)
};

std::vector<MapRequest> requestsOf(const RenderPlan& plan) {
    std::vector<MapRequest> requests;
    for (const auto& m : plan.maps)
        requests.push_back({&mapKindOf(m.kind), m.name(), m.kind, -1, m.size, m.format, m.samples, m.levels});
    for (size_t i = 0; i < plan.shadingTables.size(); ++i) {
        const PlannedShadingTable& t = plan.shadingTables[i];
        requests.push_back({&kShadingTableKind, t.name, std::nullopt, int(i), t.size, t.format, 1, 0});
    }
    return requests;
}

} // namespace

glm::dvec3 eyeLightDirection(const ViewSetup& view, const std::vector<scene::Light>& lights) {
    if (lights.empty()) return {0, 0, 1};
    const scene::Light& l = lights.front();
    glm::dvec3 d = l.type == scene::Light::Type::Directional ? glm::dmat3(view.view) * glm::dvec3(-l.direction)
                                                             : glm::dvec3(view.view * glm::dvec4(glm::dvec3(l.position), 1.0));
    const double len = glm::length(d);
    return len > 0 ? d / len : glm::dvec3(0, 0, 1);
}

glm::vec3 skySunDirection(const scene::Scene& scene) {
    for (const auto& l : scene.lights)
        if (l.type == scene::Light::Type::Directional) return glm::normalize(-l.direction);
    return glm::normalize(glm::vec3(0.4f, 0.6f, -0.7f));
}

struct MapPasses::MapBuild {
    MapRequest request;
    scene::GeneratedMapSettings settings; // the kind's settings in the scene (generated maps)
    PlannedShadingTable table;            // texture-shading tables
    Image image;
    Unique<VkImageView> storageView;
    // Kinds built a level at a time (MapKind::buildsEachLevel): one storage view and set a level.
    std::vector<Unique<VkImageView>> levelViews;
    std::vector<DescriptorSet> levelSets;
    const MapBuild* input = nullptr; // the map it is filtered from (MapKind::input)
    int builtFromInput = 0;          // that map's build count this one was built from
    Unique<VkSampler> sampler;
    Unique<VkPipeline> pipeline;
    DescriptorSet set;
    int mipChain = -1; // the downsampler's handle of this map's levels; -1: one level
    bool built = false;
    glm::mat3 builtRotation{0};
    glm::vec3 builtLight{0};
    bool pendingTiming = false;
    int builtFromSceneCube = 0; // the scene cube's build count this map was built from
    double lastMs = 0;
    int builds = 0;

    MapBuildInputs inputs() const {
        MapBuildInputs in;
        in.size = request.size;
        in.samples = request.samples;
        in.settings = request.generated ? &settings : nullptr;
        in.table = request.tableIndex >= 0 ? &table : nullptr;
        in.levels = image.desc.mipLevels;
        if (input) in.inputSize = input->request.size;
        return in;
    }
};

MapPasses::MapPasses(VulkanContext& ctx, ShaderCompiler& compiler, CommandRunner& runner, GpuScene& gpuScene,
                     const scene::Scene& scene, const RenderPlan& plan, const SceneCubePass* sceneCube)
    : ctx_(ctx), runner_(runner), scene_(scene), sceneCube_(sceneCube) {
    sunDirection_ = skySunDirection(scene);
    bool needsEnvironment = false;
    for (const auto& m : plan.maps) needsEnvironment |= mapKindOf(m.kind).samplesEnvironment;
    if (needsEnvironment) environment_ = resolveEnvironmentSource(ctx, gpuScene, scene, sceneCube);

    setLayout_ = createDescriptorSetLayout(
        ctx, {{BINDING_MAP_OUTPUT, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},
              {BINDING_MAP_ENVIRONMENT, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT}});
    pipelineLayout_ = createPipelineLayout(ctx, {setLayout_}, kMaxMapParamsBytes, VK_SHADER_STAGE_COMPUTE_BIT);

    std::vector<std::vector<uint32_t>> spirv; // one per map; the pipelines are made together below
    for (const MapRequest& request : requestsOf(plan)) {
        auto map = std::make_unique<MapBuild>();
        map->request = request;
        if (request.generated) map->settings = scene::generatedMapSettings(scene.environment, *request.generated);
        if (request.tableIndex >= 0) map->table = plan.shadingTables[size_t(request.tableIndex)];
        createImage(compiler, *map);
        findInput(*map);
        writeDescriptorSets(gpuScene, *map);
        spirv.push_back(compileShader(compiler, *map));
        maps_.push_back(std::move(map));
    }
    std::vector<Unique<VkPipeline>> pipelines = createComputePipelines(ctx, pipelineLayout_, spirv);
    for (size_t i = 0; i < maps_.size(); ++i) maps_[i]->pipeline = std::move(pipelines[i]);
}

// The map's image in its kind's shape (mip levels where the kind is mipmapped and the format can
// be downsampled in compute), its storage views and its sampler.
void MapPasses::createImage(ShaderCompiler& compiler, MapBuild& map) {
    const MapKind& kind = *map.request.kind;
    const bool cube = kind.shape == MapKind::Shape::Cube;
    ImageDesc desc;
    desc.width = map.request.size;
    desc.height = kind.shape == MapKind::Shape::Row ? 1 : map.request.size;
    desc.format = vulkanFormat(map.request.format);
    desc.layers = cube ? 6 : 1;
    desc.cube = cube;
    desc.mipLevels = kind.mipmapped && MipDownsampler::supports(ctx_, desc.format) ? mipLevelCount(desc.width, desc.height) : 1;
    desc.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                 VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    if (kind.buildsEachLevel) desc.mipLevels = map.request.levels ? map.request.levels : mipLevelCount(desc.width, desc.height);
    map.image = obscura::createImage(ctx_, desc);
    if (desc.mipLevels > 1 && !kind.buildsEachLevel) {
        if (!downsampler_) downsampler_ = std::make_unique<MipDownsampler>(ctx_, compiler);
        map.mipChain = downsampler_->add(map.image);
    }
    map.storageView = createImageView(ctx_, map.image.image, cube ? VK_IMAGE_VIEW_TYPE_2D_ARRAY : VK_IMAGE_VIEW_TYPE_2D,
                                      desc.format, VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, desc.layers);
    if (kind.buildsEachLevel)
        for (uint32_t level = 0; level < desc.mipLevels; ++level)
            map.levelViews.push_back(createImageView(ctx_, map.image.image, VK_IMAGE_VIEW_TYPE_2D_ARRAY, desc.format,
                                                     VK_IMAGE_ASPECT_COLOR_BIT, level, 1, 0, desc.layers));
    SamplerDesc sd;
    sd.wrapU = kind.wrapU;
    sd.wrapV = sd.wrapW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    map.sampler = createSampler(ctx_, sd);
}

// A kind filtered from another map samples that map, which the plan builds before it.
void MapPasses::findInput(MapBuild& map) const {
    const std::optional<GeneratedMap>& input = map.request.kind->input;
    if (!input) return;
    for (const auto& built : maps_)
        if (built->request.generated == *input) map.input = built.get();
    if (!map.input)
        throw DeviceError("map " + map.request.name + " is filtered from " + scene::toString(*input) +
                          ", which the plan does not build before it");
}

// The map's descriptor set (and one a level for kinds built a level at a time): its storage view
// as the output, and what it samples (the environment, the map it is filtered from, or the
// placeholder) as the source.
void MapPasses::writeDescriptorSets(GpuScene& gpuScene, MapBuild& map) {
    const bool sampled = map.request.kind->samplesEnvironment && environment_.image;
    VkImageView sourceView = sampled ? environment_.image->view : gpuScene.placeholder().view;
    VkSampler sourceSampler = sampled ? environment_.sampler : gpuScene.placeholderSampler();
    if (map.input) sourceView = map.input->image.view, sourceSampler = map.input->sampler;
    auto setFor = [&](VkImageView output) {
        DescriptorSet set = allocateDescriptorSet(
            ctx_, setLayout_, {{VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1}, {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1}});
        writeImageDescriptor(ctx_, set, BINDING_MAP_OUTPUT, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, output, VK_NULL_HANDLE,
                             VK_IMAGE_LAYOUT_GENERAL);
        writeImageDescriptor(ctx_, set, BINDING_MAP_ENVIRONMENT, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, sourceView,
                             sourceSampler, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
        return set;
    };
    map.set = setFor(map.storageView);
    for (const auto& view : map.levelViews) map.levelSets.push_back(setFor(view));
}

// The kind's compute shader with the map's format, samples and the kind's own defines.
std::vector<uint32_t> MapPasses::compileShader(ShaderCompiler& compiler, const MapBuild& map) const {
    const MapKind& kind = *map.request.kind;
    ShaderDefines defines{{"MAP_FORMAT", glslFormat(map.request.format)}, {"MAP_SAMPLES", std::to_string(map.request.samples)}};
    if (kind.samplesEnvironment)
        for (const auto& d : environment_.defines()) defines.push_back(d);
    if (kind.addDefines) kind.addDefines(map.inputs(), defines);
    return compiler.compile(ShaderStage::Compute, kind.shader, defines);
}

MapPasses::~MapPasses() = default;

void MapPasses::record(VkCommandBuffer cmd, const ViewSetup& view, const std::vector<scene::Light>& lights, GpuTimer& timer,
                       uint32_t& interval, std::vector<PassTiming>& passes) {
    const glm::mat3 eyeToWorld = glm::mat3(glm::transpose(glm::dmat3(view.view))); // inverse of a rotation
    const glm::vec3 light(eyeLightDirection(view, lights));
    for (auto& map : maps_) {
        map->pendingTiming = false;
        const MapKind& kind = *map->request.kind;
        const int cubeBuilds = sceneCube_ ? sceneCube_->builds() : 0;
        bool stale = !map->built;
        if (kind.followsViewRotation && map->builtRotation != eyeToWorld) stale = true;
        if (kind.followsLight && map->builtLight != light) stale = true;
        if (kind.samplesEnvironment && map->builtFromSceneCube != cubeBuilds) stale = true;
        if (map->input && map->builtFromInput != map->input->builds) stale = true;
        if (!stale) continue;

        MapBuildInputs inputs = map->inputs();
        inputs.eyeToWorld = eyeToWorld;
        inputs.sunDirection = sunDirection_;
        inputs.lightDirection = light;
        alignas(16) unsigned char params[kMaxMapParamsBytes];
        const uint32_t paramBytes = kind.writeParams(inputs, params);

        timer.begin(cmd, interval);
        if (kind.buildsEachLevel) {
            recordEachLevel(cmd, *map, inputs);
        } else {
            const VkPipelineStageFlags2 compute = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
            transitionImage(cmd, map->image,
                            {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, compute,
                             VK_ACCESS_2_MEMORY_READ_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT},
                            0, 1);
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, map->pipeline);
            const VkDescriptorSet set = map->set;
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipelineLayout_, 0, 1, &set, 0, nullptr);
            vkCmdPushConstants(cmd, pipelineLayout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, paramBytes, params);
            const uint32_t n = map->request.size;
            const uint32_t rows = kind.shape == MapKind::Shape::Row ? 1 : n;
            vkCmdDispatch(cmd, (n + kind.localSizeX - 1) / kind.localSizeX, (rows + kind.localSizeY - 1) / kind.localSizeY,
                          kind.shape == MapKind::Shape::Cube ? 6 : 1);
            if (map->mipChain >= 0)
                downsampler_->record(cmd, map->mipChain);
            else
                transitionImage(cmd, map->image,
                                {VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, compute,
                                 VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                                 VK_ACCESS_2_SHADER_READ_BIT});
        }
        timer.end(cmd, interval);
        interval++;
        passes.push_back({"build " + map->request.name, "compute", 0});
        map->built = true;
        map->builtRotation = eyeToWorld;
        map->builtLight = light;
        map->builtFromSceneCube = sceneCube_ ? sceneCube_->builds() : 0;
        map->builtFromInput = map->input ? map->input->builds : 0;
        map->pendingTiming = true;
        map->builds++;
    }
}

// A kind built a level at a time: every level GENERAL, one dispatch a level with its own
// parameters (MapBuildInputs::level), then all of them read-only for the materials.
void MapPasses::recordEachLevel(VkCommandBuffer cmd, MapBuild& map, MapBuildInputs inputs) {
    const MapKind& kind = *map.request.kind;
    const VkPipelineStageFlags2 compute = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
    transitionImage(cmd, map.image,
                    {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, compute,
                     VK_ACCESS_2_MEMORY_READ_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT});
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, map.pipeline);
    for (uint32_t level = 0; level < map.image.desc.mipLevels; ++level) {
        inputs.level = level;
        alignas(16) unsigned char params[kMaxMapParamsBytes];
        const uint32_t paramBytes = kind.writeParams(inputs, params);
        const VkDescriptorSet set = map.levelSets[level];
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipelineLayout_, 0, 1, &set, 0, nullptr);
        vkCmdPushConstants(cmd, pipelineLayout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, paramBytes, params);
        const uint32_t n = std::max(map.request.size >> level, 1u);
        vkCmdDispatch(cmd, (n + kind.localSizeX - 1) / kind.localSizeX, (n + kind.localSizeY - 1) / kind.localSizeY,
                      kind.shape == MapKind::Shape::Cube ? 6 : 1);
    }
    transitionImage(cmd, map.image,
                    {VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, compute,
                     VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_ACCESS_2_SHADER_READ_BIT});
}

void MapPasses::invalidate() {
    for (auto& map : maps_) map->built = false;
}

void MapPasses::noteTimings(const std::vector<PassTiming>& passes) {
    for (auto& map : maps_) {
        if (!map->pendingTiming) continue;
        for (const auto& p : passes)
            if (p.name == "build " + map->request.name) map->lastMs = p.ms;
        map->pendingTiming = false;
    }
}

const Image& MapPasses::image(GeneratedMap kind) const {
    for (const auto& m : maps_)
        if (m->request.generated == kind) return m->image;
    throw DeviceError(std::string("map ") + scene::toString(kind) + " is not in the render plan");
}

VkSampler MapPasses::sampler(GeneratedMap kind) const {
    for (const auto& m : maps_)
        if (m->request.generated == kind) return m->sampler;
    throw DeviceError(std::string("map ") + scene::toString(kind) + " is not in the render plan");
}

const Image& MapPasses::shadingTableImage(int index) const {
    for (const auto& m : maps_)
        if (m->request.tableIndex == index) return m->image;
    throw DeviceError("texture-shading table " + std::to_string(index) + " is not in the render plan");
}

VkSampler MapPasses::shadingTableSampler(int index) const {
    for (const auto& m : maps_)
        if (m->request.tableIndex == index) return m->sampler;
    throw DeviceError("texture-shading table " + std::to_string(index) + " is not in the render plan");
}

nlohmann::json MapPasses::toJson() const {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& m : maps_)
        j.push_back({{"name", m->request.name},
                     {"size", m->request.size},
                     {"format", scene::toString(m->request.format)},
                     {"samples", m->request.samples},
                     {"ms", m->lastMs},
                     {"builds", m->builds},
                     {"bytes", m->image.bytes},
                     {"mipLevels", m->image.desc.mipLevels}});
    return j;
}

std::vector<float> MapPasses::readTexels(const Image& image, uint32_t layer, uint32_t mip) {
    const auto bytes = readImage(runner_, image, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, layer, mip);
    std::vector<float> out(size_t(std::max(1u, image.desc.width >> mip)) * std::max(1u, image.desc.height >> mip) * 4);
    for (size_t i = 0; i < out.size(); ++i) {
        switch (image.desc.format) {
        case VK_FORMAT_R8G8B8A8_UNORM: out[i] = float(bytes[i]) / 255.0f; break;
        case VK_FORMAT_R16G16B16A16_SFLOAT: {
            uint16_t half;
            std::memcpy(&half, bytes.data() + i * 2, 2);
            out[i] = glm::unpackHalf1x16(half);
            break;
        }
        case VK_FORMAT_R32G32B32A32_SFLOAT: std::memcpy(&out[i], bytes.data() + i * 4, 4); break;
        default: throw DeviceError("readTexels: unsupported map format");
        }
    }
    return out;
}

void MapPasses::dump(const std::filesystem::path& dir, ColorMode color) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw ioError("create the folder", dir, ec);
    static const char* faceNames[6] = {"_px", "_nx", "_py", "_ny", "_pz", "_nz"};
    for (const auto& m : maps_) {
        const uint32_t layers = m->image.desc.layers;
        // Maps built a level at a time (the prefiltered specular cube) write every level, a
        // roughness each: <name>_l<level>_<face>.png; the others their level 0.
        const uint32_t levels = m->request.kind->buildsEachLevel ? m->image.desc.mipLevels : 1;
        for (uint32_t level = 0; level < levels; ++level)
            for (uint32_t layer = 0; layer < layers; ++layer) {
                const uint32_t w = std::max(m->image.desc.width >> level, 1u), h = std::max(m->image.desc.height >> level, 1u);
                RgbaFloatImage linear{w, h, readTexels(m->image, layer, level)};
                // A colour texture is sRGB-decoded when sampled in sRGB mode, so encode it here.
                Rgba8Image png{w, h, std::vector<uint8_t>(linear.pixels.size())};
                for (size_t i = 0; i < linear.pixels.size(); ++i) {
                    const float v = (i % 4 != 3 && color == ColorMode::Srgb) ? float(srgbEncode(linear.pixels[i]))
                                                                             : std::clamp(linear.pixels[i], 0.0f, 1.0f);
                    png.pixels[i] = uint8_t(std::lround(v * 255.0f));
                }
                const std::string base = m->request.name + (levels > 1 ? "_l" + std::to_string(level) : std::string()) +
                                         (layers == 6 ? faceNames[layer] : "");
                writePng(dir / (base + ".png"), png);
                if (m->request.format != MapFormat::RGBA8) writeHdr(dir / (base + ".hdr"), linear);
            }
    }
}

} // namespace obscura
