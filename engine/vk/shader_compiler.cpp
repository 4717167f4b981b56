#include "vk/shader_compiler.h"

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <mutex>
#include <sstream>
#include <unistd.h>

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include "util/error.h"
#include "util/log.h"
#include "vk/embedded_includer.h"
#include "vk/embedded_shaders.h"

namespace obscura {
namespace {

uint64_t fnv1a(const std::string& text, uint64_t hash = 1469598103934665603ull) {
    for (unsigned char c : text) {
        hash ^= c;
        hash *= 1099511628211ull;
    }
    return hash;
}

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

std::once_flag glslangInit;

} // namespace

std::string describeDefines(const ShaderDefines& defines) {
    std::string out;
    for (const auto& d : defines) out += (out.empty() ? "" : " ") + d.name + (d.value == "1" ? "" : "=" + d.value);
    return out;
}

ShaderCompiler::ShaderCompiler(std::filesystem::path cacheDir) {
    cacheDir_ = cacheDir.empty() ? defaultCacheDir() : std::move(cacheDir);
    const char* toggle = std::getenv("OBSCURA_SHADER_CACHE");
    cacheEnabled_ = !cacheDir_.empty() && !(toggle && std::strcmp(toggle, "0") == 0);
    // The cache key covers every embedded source, so any shader edit invalidates it.
    std::string all = "glslang-12;";
    for (const auto& [name, text] : embeddedShaders()) all += name + "\n" + text + "\n";
    sourcesHash_ = fnv1a(all);
}

ShaderCompiler::~ShaderCompiler() = default;

std::vector<uint32_t> ShaderCompiler::compile(ShaderStage stage, const std::string& file, const ShaderDefines& defines) {
    const auto start = std::chrono::steady_clock::now();
    auto elapsed = [&] { return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count(); };
    std::string key = file + "|" + std::to_string(int(stage)) + "|" + describeDefines(defines);
    char name[40];
    std::snprintf(name, sizeof(name), "%016llx.spv", (unsigned long long)fnv1a(key, sourcesHash_));
    const std::filesystem::path cached = cacheDir_ / name;
    if (auto it = inMemory_.find(name); it != inMemory_.end()) {
        stats_.reused++;
        stats_.compileMs += elapsed();
        return it->second;
    }

    if (cacheEnabled_) {
        std::ifstream in(cached, std::ios::binary);
        if (in) {
            std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
            if (bytes.size() >= 20 && bytes.size() % 4 == 0) {
                std::vector<uint32_t> spirv(bytes.size() / 4);
                std::memcpy(spirv.data(), bytes.data(), bytes.size());
                if (spirv[0] == 0x07230203u) {
                    inMemory_[name] = spirv;
                    stats_.cached++;
                    stats_.compileMs += elapsed();
                    return spirv;
                }
            }
        }
    }

    std::vector<uint32_t> spirv = compileWithGlslang(stage, file, defines);
    stats_.compiled++;
    inMemory_[name] = spirv;

    if (cacheEnabled_) {
        std::error_code ec;
        std::filesystem::create_directories(cacheDir_, ec);
        const auto tmp = cached.string() + ".tmp" + std::to_string(::getpid());
        std::ofstream out(tmp, std::ios::binary);
        if (out && out.write(reinterpret_cast<const char*>(spirv.data()), std::streamsize(spirv.size() * 4))) {
            out.close();
            std::filesystem::rename(tmp, cached, ec);
        } else {
            std::filesystem::remove(tmp, ec);
        }
        if (ec) warnOnce("shader-cache", "cannot write the shader cache in " + cacheDir_.string() + ": " + ec.message());
    }
    stats_.compileMs += elapsed();
    return spirv;
}

std::vector<uint32_t> ShaderCompiler::compileWithGlslang(ShaderStage stage, const std::string& file,
                                                         const ShaderDefines& defines) {
    std::call_once(glslangInit, [] {
        glslang::InitializeProcess();
        std::atexit([] { glslang::FinalizeProcess(); });
    });
    const EShLanguage language = stage == ShaderStage::Vertex     ? EShLangVertex
                                 : stage == ShaderStage::Fragment ? EShLangFragment
                                                                  : EShLangCompute;
    const std::string& source = shaderSource(file);
    std::string preamble;
    for (const auto& d : defines) preamble += "#define " + d.name + " " + d.value + "\n";

    glslang::TShader shader(language);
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
    glslang::TProgram program;
    program.addShader(&shader);
    if (!program.link(messages))
        throw DeviceError("GLSL link of " + file + " [" + describeDefines(defines) + "] failed:\n" + program.getInfoLog());
    std::vector<uint32_t> spirv;
    glslang::SpvOptions options;
    options.disableOptimizer = true; // spirv-opt adds compile time; lavapipe's own compiler optimises
    glslang::GlslangToSpv(*program.getIntermediate(language), spirv, &options);
    return spirv;
}

} // namespace obscura
