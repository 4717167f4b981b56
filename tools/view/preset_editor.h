#pragma once
// The viewer's presets (F1-F8; tools/presets/, the same code as obscura-scene apply): the
// material under the cursor, found by a ray through the scene's BVH (engine/raytrace/bvh.h),
// gets the technique; the edited glTF document is reloaded as the scene the viewer draws and F9
// writes it to a file.
#include <filesystem>
#include <optional>
#include <string>

#include "presets.h"
#include "raytrace/bvh.h"
#include "render/camera.h"
#include "scene/scene.h"

namespace obscura::view {

// What a ray through a pixel hits first: its glTF material (-1: the default material) and node.
struct Pick {
    int material = -1;
    int node = -1;
};

class PresetEditor {
public:
    // `sceneFile`: the file the viewer shows; `saveTo`: where F9 writes (empty: obscura-view-STEM.gltf
    // or .glb in the current folder).
    PresetEditor(std::filesystem::path sceneFile, std::filesystem::path saveTo);

    // F1..F8 -> the preset of that key, in presetTable()'s order.
    static std::optional<presets::PresetKind> presetForKey(int glfwKey);
    static bool isSaveKey(int glfwKey);

    // The first surface along the ray through window pixel (x, y) of a width x height window.
    std::optional<Pick> pick(const scene::Scene& scene, const ViewSetup& view, double x, double y, uint32_t width,
                             uint32_t height);
    void sceneChanged() { bvh_.reset(); } // the next pick builds the hierarchy again

    // Applies `kind` to the picked material (or, for the default material, the node's mesh) and
    // returns the scene loaded from the edited document; a projector is placed at the camera,
    // looking at `pivot`. Throws InputError (the document then stays as it was).
    scene::Scene apply(presets::PresetKind kind, const Pick& pick, const scene::Scene& current, const ViewSetup& view,
                       const glm::dvec3& pivot);
    // Takes back the last apply() (its scene could not be drawn).
    void undo();
    // Writes the edited document; returns the path. Throws InputError or IoError.
    std::filesystem::path save();

    bool edited() const { return applied_ > 0; }
    const std::string& lastChange() const { return lastChange_; }

private:
    std::filesystem::path sceneFile_, saveTo_;
    std::optional<presets::GltfDocument> document_; // read at the first preset
    std::optional<presets::GltfDocument> previous_; // before the last apply()
    std::optional<raytrace::Bvh> bvh_;
    int applied_ = 0;
    std::string lastChange_;
};

} // namespace obscura::view
