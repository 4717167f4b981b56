#include "preset_editor.h"

#include <cctype>

#include <GLFW/glfw3.h>

#include "scene/gltf_loader.h"
#include "util/error.h"
#include "util/formatted.h"

namespace obscura::view {
namespace {

glm::dvec3 unproject(const glm::dmat4& inverseViewProjection, double ndcX, double ndcY, double depth) {
    const glm::dvec4 p = inverseViewProjection * glm::dvec4(ndcX, ndcY, depth, 1.0);
    return glm::dvec3(p) / p.w;
}

std::string triple(const glm::dvec3& v) { return formatted("%.9g,%.9g,%.9g", v.x, v.y, v.z); }

} // namespace

PresetEditor::PresetEditor(std::filesystem::path sceneFile, std::filesystem::path saveTo)
    : sceneFile_(std::move(sceneFile)), saveTo_(std::move(saveTo)) {
    if (saveTo_.empty()) {
        std::string extension = sceneFile_.extension().string();
        for (char& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
        saveTo_ = "obscura-view-" + sceneFile_.stem().string() + (extension == ".glb" ? ".glb" : ".gltf");
    }
}

std::optional<presets::PresetKind> PresetEditor::presetForKey(int glfwKey) {
    const auto& table = presets::presetTable();
    const int index = glfwKey - GLFW_KEY_F1;
    if (index < 0 || index >= int(table.size()) || index >= 8) return std::nullopt;
    return table[size_t(index)].kind;
}

bool PresetEditor::isSaveKey(int glfwKey) { return glfwKey == GLFW_KEY_F9; }

std::optional<Pick> PresetEditor::pick(const scene::Scene& scene, const ViewSetup& view, double x, double y, uint32_t width,
                                       uint32_t height) {
    if (!bvh_) bvh_ = raytrace::buildBvh(raytrace::sceneTriangles(scene));
    // The pixel's centre in Vulkan's normalised device coordinates (y down, depth 0..1); the
    // projection carries the flip, so its inverse takes the pixel back to the world.
    const double ndcX = 2.0 * (x + 0.5) / double(std::max(width, 1u)) - 1.0;
    const double ndcY = 2.0 * (y + 0.5) / double(std::max(height, 1u)) - 1.0;
    const glm::dmat4 inverse = glm::inverse(glm::dmat4(view.projection) * view.view);
    const glm::dvec3 nearPoint = unproject(inverse, ndcX, ndcY, 0.0), midPoint = unproject(inverse, ndcX, ndcY, 0.5);
    raytrace::Ray ray;
    ray.origin = glm::vec3(nearPoint);
    ray.direction = glm::vec3(midPoint - nearPoint);
    const raytrace::Hit hit = raytrace::traceClosest(*bvh_, ray);
    if (!hit) return std::nullopt;
    const raytrace::RtTriangle& t = bvh_->triangles[size_t(hit.triangle)];
    return Pick{t.material, t.node};
}

scene::Scene PresetEditor::apply(presets::PresetKind kind, const Pick& pick, const scene::Scene& current, const ViewSetup& view,
                                 const glm::dvec3& pivot) {
    if (!document_) document_ = presets::readGltfDocument(sceneFile_);
    presets::GltfDocument edited = *document_;
    presets::PresetRequest request;
    request.kind = kind;
    std::string what;
    if (pick.material >= 0) {
        request.targets.materials = {std::to_string(pick.material)};
        const auto& m = edited.json["materials"][size_t(pick.material)];
        what =
            "material " + std::to_string(pick.material) + (m.contains("name") ? " '" + m["name"].get<std::string>() + "'" : "");
    } else {
        const auto& node = edited.json["nodes"][size_t(pick.node)];
        if (!node.contains("mesh")) throw InputError("the picked node " + std::to_string(pick.node) + " has no mesh");
        request.targets.meshes = {std::to_string(node["mesh"].get<int>())};
        what = "mesh " + std::to_string(node["mesh"].get<int>()) + " (default material)";
    }
    if (kind == presets::PresetKind::Projective) {
        // The projector is where the viewer looks from.
        const glm::dvec3 eye(glm::inverse(view.view)[3]);
        request.settings["projector-position"] = triple(eye);
        request.settings["projector-target"] = triple(pivot);
    }
    const presets::PresetResult result = presets::applyPreset(edited, current, request);
    const std::vector<uint8_t> bytes = presets::serializeGltfDocument(edited);
    scene::Scene loaded = scene::loadSceneFromMemory(bytes, sceneFile_.filename().string(), edited.folder);
    previous_ = std::move(document_);
    document_ = std::move(edited);
    ++applied_;
    for (const auto& p : presets::presetTable())
        if (p.kind == kind) lastChange_ = p.name + " on " + what;
    for (const auto& note : result.notes) lastChange_ += "; " + note;
    return loaded;
}

void PresetEditor::undo() {
    if (!previous_) return;
    document_ = std::move(previous_);
    previous_.reset();
    --applied_;
    lastChange_ = "undone: " + lastChange_;
}

std::filesystem::path PresetEditor::save() {
    if (!document_) document_ = presets::readGltfDocument(sceneFile_);
    presets::GltfDocument out = *document_;
    presets::relocateGltfDocument(out, saveTo_.parent_path().empty() ? std::filesystem::path(".") : saveTo_.parent_path());
    presets::writeGltfDocument(out, saveTo_);
    return saveTo_;
}

} // namespace obscura::view
