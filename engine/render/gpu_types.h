#pragma once
// The C++ view of shaders/shader_interface.h: the same structs and values the GLSL sees,
// with vec4 / ivec4 / mat4 as GLM types. Value-initialise them (`GpuFrameData data{};`): the
// shared structs carry no default member initialisers, since GLSL has none.
#include <glm/glm.hpp>

namespace obscura::gpu {
using vec4 = glm::vec4;
using ivec4 = glm::ivec4;
using mat4 = glm::mat4;
#include "shader_interface.h"
} // namespace obscura::gpu

namespace obscura {

constexpr int kMaxLights = MAX_LIGHTS;
using GpuLight = gpu::LightData;
using GpuFrameData = gpu::FrameData;
using GpuMaterialData = gpu::MaterialData;
using GpuDrawData = gpu::DrawData;

static_assert(sizeof(GpuDrawData) <= 128, "push constants must fit the 128-byte minimum");
// Each map kind's push constants are checked where it writes them (render/maps/map_kind.h copyParams).

// One element of the instance-rate vertex buffer (mesh.vert's inInstance*): the instance's
// transform before the draw's modelView (EXT_mesh_gpu_instancing; identity for ordinary
// nodes) and its inverse transpose for normals (the columns of a mat3, w unused).
struct GpuInstance {
    glm::mat4 local{1};
    glm::vec4 normalColumns[3]{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}};
};
static_assert(sizeof(GpuInstance) == 112);

} // namespace obscura
