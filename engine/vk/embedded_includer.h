#pragma once
// Resolves a shader's #include "x.glsl" against the shaders embedded from shaders/, for glslang.
// Used by the run-time compiler and by the build-time interface check.
#include <glslang/Public/ShaderLang.h>

#include "vk/embedded_shaders.h"

namespace obscura {

class EmbeddedIncluder : public glslang::TShader::Includer {
public:
    IncludeResult* includeLocal(const char* headerName, const char*, size_t) override { return lookup(headerName); }
    IncludeResult* includeSystem(const char* headerName, const char*, size_t) override { return lookup(headerName); }
    void releaseInclude(IncludeResult* result) override { delete result; }

private:
    IncludeResult* lookup(const char* name) {
        const auto& sources = embeddedShaders();
        auto it = sources.find(name);
        if (it == sources.end()) return nullptr; // glslang reports the failed include
        return new IncludeResult(it->first, it->second.data(), it->second.size(), nullptr);
    }
};

} // namespace obscura
