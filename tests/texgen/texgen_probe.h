#pragma once
// Runs shaders/texgen_probe.comp (the GLSL texgen include, the texture matrix and the
// projective divide) on the test device over a list of vertices, for one set of modes.
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "texgen_reference.h"
#include "vk/context.h"
#include "vk/shader_compiler.h"

namespace obscura::test {

// std430 mirror of ProbeVertex in texgen_probe.comp (vec4s and a mat4 only: no padding).
struct ProbeVertex {
    glm::vec4 objectPosition{0, 0, 0, 1};
    glm::vec4 eyePosition{0, 0, 0, 1};
    glm::vec4 eyeNormal{0, 0, 1, 0};
    glm::vec4 texcoord{0};
    glm::vec4 planes[4]{};
    glm::mat4 textureMatrix{1};
};
static_assert(sizeof(ProbeVertex) == 8 * 16 + 64);

struct ProbeResult {
    glm::vec4 generated;
    glm::vec4 transformed;
    glm::vec4 projected;     // xy
    glm::vec4 cubeDirection; // xyz
};
static_assert(sizeof(ProbeResult) == 64);

// The shader defines of a mode set: TEXGEN_S/T/R/Q = the mode numbers of texgen.glsl.
ShaderDefines texgenDefines(const texgen::TexgenModes& modes);
std::string describe(const texgen::TexgenModes& modes);

std::vector<ProbeResult> runTexgenProbe(VulkanContext& ctx, ShaderCompiler& compiler, const texgen::TexgenModes& modes,
                                        const std::vector<ProbeVertex>& vertices);

// The reference's view of a probe vertex: the float32 inputs, exactly, in double.
texgen::TexgenVertex referenceVertex(const ProbeVertex& v);
texgen::TexgenPlanes referencePlanes(const ProbeVertex& v);

} // namespace obscura::test
