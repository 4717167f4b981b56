// The texture-shading lookup table of OBSCURA_texture_shading, Phong or Seeliger
// (shaders/shading_table.comp; CPU references reference::phongTable, reference::seeligerTable).
#include "render/gpu_types.h"
#include "render/maps/map_kind.h"

namespace obscura {
namespace {

void addShadingTableDefines(const MapBuildInputs& in, ShaderDefines& defines) {
    const bool phong = !in.table || in.table->model == scene::ShadingModel::Phong;
    defines.push_back({"SHADING_TABLE_MODEL", std::to_string(phong ? SHADING_MODEL_PHONG : SHADING_MODEL_SEELIGER)});
}

uint32_t writeShadingTableParams(const MapBuildInputs& in, void* out) {
    gpu::ShadingTableParams p{};
    if (in.table) {
        p.ambient = glm::vec4(in.table->ambient, 0.0f);
        p.diffuse = glm::vec4(in.table->diffuse, 0.0f);
        p.specularShininess = glm::vec4(in.table->specular, in.table->shininess);
    }
    p.sizes = glm::ivec4(int(in.size), 1, 0, 0);
    return copyParams(p, out);
}

} // namespace

const MapKind kShadingTableKind = {
    .shader = "shading_table.comp",
    .shape = MapKind::Shape::Square,
    .mipmapped = false, // looked up at exact (s, t)
    .addDefines = addShadingTableDefines,
    .writeParams = writeShadingTableParams,
};

} // namespace obscura
