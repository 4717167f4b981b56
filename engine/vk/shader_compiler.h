#pragma once
// GLSL -> SPIR-V with the glslang library at run time. Each variant is the same source
// with a different set of #defines, so a scene compiles only the variants it uses.
// Compiled SPIR-V is kept in a cache folder (vk/shader_cache.h) so a second run skips glslang.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "vk/shader_cache.h"

namespace obscura {

enum class ShaderStage { Vertex, Fragment, Compute };

struct ShaderDefine {
    std::string name;
    std::string value = "1";
};
using ShaderDefines = std::vector<ShaderDefine>;

// One input or output between shader stages that a variant's code actually reads (inputs) or
// writes (outputs), from glslang's reflection; built-ins (gl_*) are left out.
struct StageVarying {
    std::string name;
    int location = -1;
    int components = 0; // floats (a mat3 is 9)
    bool flat = false;
};
struct StageInterface {
    std::vector<StageVarying> inputs, outputs;
    int outputComponents() const;
    int inputComponents() const;
};

struct ShaderCompilerStats {
    uint32_t compiled = 0; // glslang ran
    uint32_t cached = 0;   // SPIR-V came from the cache folder
    uint32_t reused = 0;   // SPIR-V this process had compiled or loaded already (batch mode)
    uint32_t damaged = 0;  // cache entries found bad (checksum, size, key), compiled again and replaced
    double compileMs = 0;  // time spent in glslang and the cache
};

class ShaderCompiler {
public:
    // cacheDir empty: the default ($OBSCURA_CACHE_DIR, else $XDG_CACHE_HOME/obscura, else
    // ~/.cache/obscura); OBSCURA_SHADER_CACHE=0 turns the cache off. The folder is kept within
    // $OBSCURA_SHADER_CACHE_MAX_MB (default 256) by removing the least recently used entries.
    explicit ShaderCompiler(std::filesystem::path cacheDir = {});
    ~ShaderCompiler();

    std::vector<uint32_t> compile(ShaderStage stage, const std::string& file, const ShaderDefines& defines);
    // The stage's active inputs and outputs (reflection of the GLSL; compiles, never cached).
    StageInterface reflectInterface(ShaderStage stage, const std::string& file, const ShaderDefines& defines);
    const ShaderCompilerStats& stats() const { return stats_; }
    const std::filesystem::path& cacheDir() const { return cacheDir_; }
    // The cache key of a variant: the compiler's version, the embedded sources' hash, the file,
    // the stage and the defines.
    std::string cacheKey(ShaderStage stage, const std::string& file, const ShaderDefines& defines) const;

private:
    std::vector<uint32_t> compileWithGlslang(ShaderStage stage, const std::string& file, const ShaderDefines& defines);
    std::map<std::string, std::vector<uint32_t>> inMemory_; // by cache key, for batch mode
    std::filesystem::path cacheDir_;
    ShaderCache cache_;
    std::string sourcesId_; // the compiler version and a hash of every embedded source
    ShaderCompilerStats stats_;
};

std::string describeDefines(const ShaderDefines& defines);

} // namespace obscura
