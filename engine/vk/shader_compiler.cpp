#include "vk/shader_compiler.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <memory>
#include <mutex>

#include <glslang/build_info.h>
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include "util/error.h"
#include "util/log.h"
#include "vk/embedded_includer.h"
#include "vk/embedded_shaders.h"

namespace obscura {
namespace {

const std::string& shaderSource(const std::string& name) {
    const auto& sources = embeddedShaders();
    auto it = sources.find(name);
    if (it == sources.end()) throw DeviceError("shader '" + name + "' is not among the embedded shaders");
    return it->second;
}

std::filesystem::path defaultCacheDir() {
    if (const char* dir = std::getenv("OBSCURA_CACHE_DIR")) return dir;
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return std::filesystem::path(xdg) / "obscura";
    if (const char* home = std::getenv("HOME"); home && *home) return std::filesystem::path(home) / ".cache" / "obscura";
    return {};
}

bool cacheTurnedOff() {
    const char* toggle = std::getenv("OBSCURA_SHADER_CACHE");
    return toggle && std::strcmp(toggle, "0") == 0;
}

uint64_t cacheBound() {
    const char* text = std::getenv("OBSCURA_SHADER_CACHE_MAX_MB");
    const double mb = text && *text ? std::strtod(text, nullptr) : 256.0;
    return uint64_t(std::max(mb, 0.0) * 1024.0 * 1024.0);
}

std::once_flag glslangInit;

} // namespace

std::string describeDefines(const ShaderDefines& defines) {
    std::string out;
    for (const auto& d : defines) out += (out.empty() ? "" : " ") + d.name + (d.value == "1" ? "" : "=" + d.value);
    return out;
}

ShaderCompiler::ShaderCompiler(std::filesystem::path cacheDir)
    : cacheDir_(cacheDir.empty() ? defaultCacheDir() : std::move(cacheDir)),
      cache_(cacheTurnedOff() ? std::filesystem::path() : cacheDir_, cacheBound()) {
    // The key covers the compiler's version and every embedded source, so a new glslang or
    // any shader edit misses.
    std::string all;
    for (const auto& [name, text] : embeddedShaders()) all += name + "\n" + text + "\n";
    char hash[17];
    std::snprintf(hash, sizeof hash, "%016llx", (unsigned long long)fnv1a64(all.data(), all.size()));
    sourcesId_ = "glslang " + std::to_string(GLSLANG_VERSION_MAJOR) + "." + std::to_string(GLSLANG_VERSION_MINOR) + "." +
                 std::to_string(GLSLANG_VERSION_PATCH) + GLSLANG_VERSION_FLAVOR + "; sources " + hash;
}

ShaderCompiler::~ShaderCompiler() = default;

std::string ShaderCompiler::cacheKey(ShaderStage stage, const std::string& file, const ShaderDefines& defines) const {
    return sourcesId_ + "; " + file + "|" + std::to_string(int(stage)) + "|" + describeDefines(defines);
}

std::vector<uint32_t> ShaderCompiler::compile(ShaderStage stage, const std::string& file, const ShaderDefines& defines) {
    const auto start = std::chrono::steady_clock::now();
    auto elapsed = [&] { return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count(); };
    const std::string key = cacheKey(stage, file, defines);
    if (auto it = inMemory_.find(key); it != inMemory_.end()) {
        stats_.reused++;
        stats_.compileMs += elapsed();
        return it->second;
    }
    const uint32_t damagedBefore = cache_.stats().damaged;
    if (auto spirv = cache_.load(key)) {
        inMemory_[key] = *spirv;
        stats_.cached++;
        stats_.compileMs += elapsed();
        return std::move(*spirv);
    }
    stats_.damaged += cache_.stats().damaged - damagedBefore;

    std::vector<uint32_t> spirv = compileWithGlslang(stage, file, defines);
    stats_.compiled++;
    inMemory_[key] = spirv;
    cache_.store(key, spirv);
    stats_.compileMs += elapsed();
    return spirv;
}

namespace {

EShLanguage languageOf(ShaderStage stage) {
    return stage == ShaderStage::Vertex ? EShLangVertex : stage == ShaderStage::Fragment ? EShLangFragment : EShLangCompute;
}

int sumComponents(const std::vector<StageVarying>& varyings) {
    int n = 0;
    for (const auto& v : varyings) n += v.components;
    return n;
}

// A variant parsed and linked by glslang (the program is destroyed before the shader it links).
struct LinkedGlsl {
    std::unique_ptr<glslang::TShader> shader;
    std::unique_ptr<glslang::TProgram> program;
};

LinkedGlsl linkGlsl(EShLanguage language, const std::string& file, const ShaderDefines& defines) {
    std::call_once(glslangInit, [] {
        glslang::InitializeProcess();
        std::atexit([] { glslang::FinalizeProcess(); });
    });
    const std::string& source = shaderSource(file);
    std::string preamble;
    for (const auto& d : defines) preamble += "#define " + d.name + " " + d.value + "\n";
    LinkedGlsl out{std::make_unique<glslang::TShader>(language), std::make_unique<glslang::TProgram>()};
    glslang::TShader& shader = *out.shader;
    const char* text = source.c_str();
    const char* names = file.c_str();
    shader.setStringsWithLengthsAndNames(&text, nullptr, &names, 1);
    shader.setPreamble(preamble.c_str());
    shader.setEnvInput(glslang::EShSourceGlsl, language, glslang::EShClientVulkan, 100);
    shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_3);
    shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_6);
    EmbeddedIncluder includer;
    const EShMessages messages = EShMessages(EShMsgSpvRules | EShMsgVulkanRules);
    if (!shader.parse(GetDefaultResources(), 460, false, messages, includer))
        throw DeviceError("GLSL compile of " + file + " [" + describeDefines(defines) + "] failed:\n" + shader.getInfoLog());
    out.program->addShader(&shader);
    if (!out.program->link(messages))
        throw DeviceError("GLSL link of " + file + " [" + describeDefines(defines) + "] failed:\n" + out.program->getInfoLog());
    return out;
}

std::vector<StageVarying> activeVaryings(int count, const std::function<const glslang::TObjectReflection&(int)>& get) {
    std::vector<StageVarying> out;
    for (int i = 0; i < count; ++i) {
        const glslang::TObjectReflection& r = get(i);
        if (!r.getType() || r.name.rfind("gl_", 0) == 0 || r.getType()->isBuiltIn() ||
            r.getType()->getBasicType() == glslang::EbtBlock)
            continue; // gl_Position and its gl_PerVertex block (the mesh stages pass no other block)
        const glslang::TQualifier& q = r.getType()->getQualifier();
        out.push_back({r.name, q.hasLocation() ? int(q.layoutLocation) : -1, r.getType()->computeNumComponents(), bool(q.flat)});
    }
    return out;
}

} // namespace

int StageInterface::outputComponents() const { return sumComponents(outputs); }
int StageInterface::inputComponents() const { return sumComponents(inputs); }

StageInterface ShaderCompiler::reflectInterface(ShaderStage stage, const std::string& file, const ShaderDefines& defines) {
    const LinkedGlsl linked = linkGlsl(languageOf(stage), file, defines);
    glslang::TProgram& program = *linked.program;
    if (!program.buildReflection(EShReflectionIntermediateIO)) // the I/O between stages, not only the program's
        throw DeviceError("GLSL reflection of " + file + " [" + describeDefines(defines) + "] failed");
    StageInterface result;
    result.inputs = activeVaryings(
        program.getNumPipeInputs(), [&](int i) -> const auto& { return program.getPipeInput(i); });
    result.outputs = activeVaryings(
        program.getNumPipeOutputs(), [&](int i) -> const auto& { return program.getPipeOutput(i); });
    return result;
}

std::vector<uint32_t> ShaderCompiler::compileWithGlslang(ShaderStage stage, const std::string& file,
                                                         const ShaderDefines& defines) {
    const EShLanguage language = languageOf(stage);
    const LinkedGlsl linked = linkGlsl(language, file, defines);
    std::vector<uint32_t> spirv;
    glslang::SpvOptions options;
    options.disableOptimizer = true; // spirv-opt adds compile time; lavapipe's own compiler optimises
    glslang::GlslangToSpv(*linked.program->getIntermediate(language), spirv, &options);
    return spirv;
}

} // namespace obscura
