#pragma once
// GLSL -> SPIR-V with the glslang library at run time. Each variant is the same source
// with a different set of #defines, so a scene compiles only the variants it uses.
// Compiled SPIR-V is kept in a cache folder so a second run skips glslang.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace obscura {

enum class ShaderStage { Vertex, Fragment, Compute };

struct ShaderDefine {
    std::string name;
    std::string value = "1";
};
using ShaderDefines = std::vector<ShaderDefine>;

struct ShaderCompilerStats {
    uint32_t compiled = 0; // glslang ran
    uint32_t cached = 0;   // SPIR-V came from the cache folder
    uint32_t reused = 0;   // SPIR-V this process had compiled or loaded already (batch mode)
    double compileMs = 0;  // time spent in glslang and the cache
};

class ShaderCompiler {
public:
    // cacheDir empty: the default ($OBSCURA_CACHE_DIR, else $XDG_CACHE_HOME/obscura, else
    // ~/.cache/obscura); OBSCURA_SHADER_CACHE=0 turns the cache off.
    explicit ShaderCompiler(std::filesystem::path cacheDir = {});
    ~ShaderCompiler();

    std::vector<uint32_t> compile(ShaderStage stage, const std::string& file, const ShaderDefines& defines);
    const ShaderCompilerStats& stats() const { return stats_; }
    const std::filesystem::path& cacheDir() const { return cacheDir_; }

private:
    std::vector<uint32_t> compileWithGlslang(ShaderStage stage, const std::string& file, const ShaderDefines& defines);
    std::map<std::string, std::vector<uint32_t>> inMemory_; // by cache key, for batch mode
    std::filesystem::path cacheDir_;
    bool cacheEnabled_ = true;
    uint64_t sourcesHash_ = 0;
    ShaderCompilerStats stats_;
};

std::string describeDefines(const ShaderDefines& defines);

} // namespace obscura
