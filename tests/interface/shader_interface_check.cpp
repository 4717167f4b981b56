// Build-time check that the C++ and GLSL views of shaders/shader_interface.h agree: every
// shader that declares one of the shared blocks is compiled with glslang, and each member's
// offset and each block's size in glslang's reflection (std140 / std430 as the shaders declare
// them) must equal offsetof / sizeof of the C++ struct. The build runs this program after
// linking it and fails when it reports a difference; ctest runs it too.
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

#include "render/gpu_types.h"
#include "vk/embedded_includer.h"
#include "vk/embedded_shaders.h"

namespace {
using namespace obscura;

struct Expected {
    std::map<std::string, int> offsets; // reflected member name -> C++ offset
    std::map<std::string, int> blockSizes;
};

#define MEMBER(block, type, member)                                                                                              \
    { std::string(block) + "." #member, int(offsetof(type, member)) }

Expected meshExpectations() {
    Expected e;
    e.offsets = {
        MEMBER("frame", GpuFrameData, projection),
        MEMBER("frame", GpuFrameData, viewInverse),
        MEMBER("frame", GpuFrameData, ambientLight),
        MEMBER("frame", GpuFrameData, counts),
        {"frame.lights[0].position", int(offsetof(GpuFrameData, lights) + offsetof(GpuLight, position))},
        {"frame.lights[0].color", int(offsetof(GpuFrameData, lights) + offsetof(GpuLight, color))},
        {"frame.lights[0].spotDirection", int(offsetof(GpuFrameData, lights) + offsetof(GpuLight, spotDirection))},
        {"frame.lights[0].params", int(offsetof(GpuFrameData, lights) + offsetof(GpuLight, params))},
        MEMBER("material", GpuMaterialData, baseColorFactor),
        MEMBER("material", GpuMaterialData, emissiveAlphaCutoff),
        MEMBER("material", GpuMaterialData, specularShininess),
        MEMBER("material", GpuMaterialData, diffuseMetallic),
        MEMBER("material", GpuMaterialData, baseColorUvTransform),
        MEMBER("material", GpuMaterialData, texgenPlanes),
        MEMBER("material", GpuMaterialData, textureMatrix),
        MEMBER("material", GpuMaterialData, shadingAmbient),
        MEMBER("material", GpuMaterialData, shadingDiffuse),
        MEMBER("material", GpuMaterialData, shadingSpecular),
        MEMBER("material", GpuMaterialData, bumpParams),
        MEMBER("material", GpuMaterialData, metallicRoughness),
        MEMBER("draw", GpuDrawData, modelView),
        MEMBER("draw", GpuDrawData, normalMatrix),
    };
    e.blockSizes = {{"FrameBlock", int(sizeof(GpuFrameData))},
                    {"MaterialBlock", int(sizeof(GpuMaterialData))},
                    {"DrawBlock", int(sizeof(GpuDrawData))}};
    return e;
}

template <class T> void mapParams(Expected& e, std::vector<std::pair<std::string, int>> members) {
    for (auto& [name, offset] : members) e.offsets["params." + name] = offset;
    e.blockSizes["Push"] = int(sizeof(T));
}

struct Case {
    const char* file;
    EShLanguage stage;
    std::vector<std::string> defines;
    Expected expected;
};

int check(const Case& c) {
    const auto& sources = embeddedShaders();
    auto it = sources.find(c.file);
    if (it == sources.end()) {
        std::fprintf(stderr, "shader_interface_check: %s is not embedded\n", c.file);
        return 1;
    }
    std::string preamble;
    for (const auto& d : c.defines) preamble += "#define " + d + "\n";
    glslang::TShader shader(c.stage);
    const char* text = it->second.c_str();
    shader.setStrings(&text, 1);
    shader.setPreamble(preamble.c_str());
    shader.setEnvInput(glslang::EShSourceGlsl, c.stage, glslang::EShClientVulkan, 100);
    shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_3);
    shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_6);
    EmbeddedIncluder includer;
    if (!shader.parse(GetDefaultResources(), 460, false, EShMsgDefault, includer)) {
        std::fprintf(stderr, "shader_interface_check: %s does not compile:\n%s\n", c.file, shader.getInfoLog());
        return 1;
    }
    glslang::TProgram program;
    program.addShader(&shader);
    if (!program.link(EShMsgDefault) || !program.buildReflection(EShReflectionAllBlockVariables)) {
        std::fprintf(stderr, "shader_interface_check: %s does not link: %s\n", c.file, program.getInfoLog());
        return 1;
    }
    int failures = 0;
    std::map<std::string, bool> seen;
    for (int i = 0; i < program.getNumUniformVariables(); ++i) {
        const auto& u = program.getUniform(i);
        if (std::getenv("OBSCURA_INTERFACE_CHECK_VERBOSE")) std::printf("%s: %s @ %d\n", c.file, u.name.c_str(), u.offset);
        auto e = c.expected.offsets.find(u.name);
        if (e == c.expected.offsets.end()) continue;
        seen[u.name] = true;
        if (u.offset != e->second) {
            std::fprintf(stderr, "shader_interface_check: %s: %s is at byte %d in GLSL but %d in C++\n", c.file, u.name.c_str(),
                         u.offset, e->second);
            ++failures;
        }
    }
    for (const auto& [name, offset] : c.expected.offsets)
        if (!seen.count(name)) {
            std::fprintf(stderr, "shader_interface_check: %s: no member %s in the reflection\n", c.file, name.c_str());
            ++failures;
        }
    std::map<std::string, bool> seenBlocks;
    for (int i = 0; i < program.getNumUniformBlocks(); ++i) {
        const auto& b = program.getUniformBlock(i);
        auto e = c.expected.blockSizes.find(b.name);
        if (e == c.expected.blockSizes.end()) continue;
        seenBlocks[b.name] = true;
        if (b.size != e->second) {
            std::fprintf(stderr, "shader_interface_check: %s: block %s is %d bytes in GLSL but %d in C++\n", c.file,
                         b.name.c_str(), b.size, e->second);
            ++failures;
        }
    }
    for (const auto& [name, size] : c.expected.blockSizes)
        if (!seenBlocks.count(name)) {
            std::fprintf(stderr, "shader_interface_check: %s: no block %s in the reflection\n", c.file, name.c_str());
            ++failures;
        }
    return failures;
}

} // namespace

int main() {
    glslang::InitializeProcess();
    std::vector<Case> cases;
    const std::vector<std::string> all = {"OBSCURA_CHECK_ALL_VARIANTS 1"};
    cases.push_back({"mesh.vert", EShLangVertex, all, meshExpectations()});
    { // the all-variants fragment shader samples per-vertex texture shading: only material is active
        Expected frag = meshExpectations();
        std::erase_if(frag.offsets, [](const auto& kv) { return kv.first.rfind("material.", 0) != 0; });
        frag.blockSizes = {{"MaterialBlock", int(sizeof(GpuMaterialData))}};
        cases.push_back({"mesh.frag", EShLangFragment, all, frag});
        // the per-pixel lit variant reads the frame block in the fragment shader (its material
        // colour and constants come from the vertex stage: no material member is read per pixel)
        Expected lit = meshExpectations();
        std::erase_if(lit.offsets, [](const auto& kv) { return kv.first.rfind("frame.", 0) != 0; });
        lit.blockSizes.erase("DrawBlock");
        lit.blockSizes.erase("MaterialBlock");
        cases.push_back({"mesh.frag", EShLangFragment, {"LIT 1", "HAS_BASE_COLOR_TEXTURE 1"}, lit});
    }
    {
        Expected e;
        mapParams<gpu::EnvironmentMapParams>(e, {{"eyeToWorld", offsetof(gpu::EnvironmentMapParams, eyeToWorld)},
                                                 {"sunDirection", offsetof(gpu::EnvironmentMapParams, sunDirection)},
                                                 {"sizes", offsetof(gpu::EnvironmentMapParams, sizes)}});
        cases.push_back({"sphere_map.comp", EShLangCompute, {}, e});
        cases.push_back({"cube_map.comp", EShLangCompute, {}, e});
    }
    {
        Expected e;
        mapParams<gpu::PhongMapParams>(e, {{"eyeToWorld", offsetof(gpu::PhongMapParams, eyeToWorld)},
                                           {"lightDirection", offsetof(gpu::PhongMapParams, lightDirection)},
                                           {"specularShininess", offsetof(gpu::PhongMapParams, specularShininess)},
                                           {"sizes", offsetof(gpu::PhongMapParams, sizes)}});
        cases.push_back({"phong_map.comp", EShLangCompute, {}, e});
    }
    {
        Expected e;
        mapParams<gpu::ShadingTableParams>(e, {{"ambient", offsetof(gpu::ShadingTableParams, ambient)},
                                               {"diffuse", offsetof(gpu::ShadingTableParams, diffuse)},
                                               {"specularShininess", offsetof(gpu::ShadingTableParams, specularShininess)},
                                               {"sizes", offsetof(gpu::ShadingTableParams, sizes)}});
        cases.push_back({"shading_table.comp", EShLangCompute, {}, e});
    }
    {
        Expected e;
        mapParams<gpu::ContourStripesParams>(e, {{"stripeWidth", offsetof(gpu::ContourStripesParams, stripeWidth)},
                                                 {"sizes", offsetof(gpu::ContourStripesParams, sizes)}});
        cases.push_back({"contour_stripes.comp", EShLangCompute, {}, e});
    }
    {
        Expected e;
        mapParams<gpu::ImageBasedLightParams>(e, {{"roughnessSource", offsetof(gpu::ImageBasedLightParams, roughnessSource)},
                                                  {"sizes", offsetof(gpu::ImageBasedLightParams, sizes)}});
        cases.push_back({"ibl_specular.comp", EShLangCompute, {}, e});
        cases.push_back({"ibl_irradiance.comp", EShLangCompute, {}, e});
        Expected table = e;
        table.offsets.erase("params.roughnessSource"); // the table needs only its size
        cases.push_back({"brdf_table.comp", EShLangCompute, {}, table});
    }
    for (const char* stage : {"background.vert", "background.frag"}) {
        Expected e;
        e.offsets["background.clipToWorldDirection"] = int(offsetof(gpu::BackgroundParams, clipToWorldDirection));
        e.offsets["background.sunDirection"] = int(offsetof(gpu::BackgroundParams, sunDirection));
        e.blockSizes["BackgroundBlock"] = int(sizeof(gpu::BackgroundParams));
        if (std::string(stage) == "background.vert") e.offsets.erase("background.sunDirection"); // unused there
        cases.push_back({stage, std::string(stage) == "background.vert" ? EShLangVertex : EShLangFragment, {}, e});
    }
    int failures = 0;
    size_t members = 0;
    for (const auto& c : cases) {
        failures += check(c);
        members += c.expected.offsets.size();
    }
    glslang::FinalizeProcess();
    if (failures) {
        std::fprintf(stderr, "shader_interface_check: %d difference(s) between shaders/shader_interface.h as C++ and as GLSL\n",
                     failures);
        return 1;
    }
    std::printf("shader_interface_check: %zu shaders, %zu members agree\n", cases.size(), members);
    return 0;
}
