#pragma once
// The techniques applied to any glTF file (obscura-scene apply, and the viewer's preset keys):
// each preset writes the OBSCURA_* objects of one technique (docs/extensions/) onto the materials
// the user names, adds what they sample (OBSCURA_environment's maps, images, textures) and
// leaves everything else of the file as it was.
#include <map>
#include <string>
#include <vector>

#include "gltf_document.h"
#include "scene/scene.h"

namespace obscura::presets {

enum class PresetKind { ChromeSphere, ChromeCube, Contours, TextureShading, Skin, PhongMap, Bump, Projective };

struct PresetInfo {
    PresetKind kind;
    std::string name;                 // as the command line spells it: "chrome-sphere"
    std::string summary;              // one line for --help and the viewer's overlay
    std::vector<std::string> options; // the settings it takes (names without "--")
};
const std::vector<PresetInfo>& presetTable();
// Throws InputError listing the presets for an unknown name.
const PresetInfo& presetNamed(const std::string& name);

// What to apply the preset to: materials and meshes, each a name or an index (all digits);
// both empty: every material, and a new one for primitives that have none. A mesh's
// primitives get a copy of their material where it is shared with a mesh not named.
struct PresetTargets {
    std::vector<std::string> materials;
    std::vector<std::string> meshes;
};

struct PresetRequest {
    PresetKind kind = PresetKind::ChromeSphere;
    PresetTargets targets;
    std::map<std::string, std::string> settings; // option name -> its text, as given; absent: the default
    std::vector<std::string> unknownArguments;   // command-line words nothing took, listed with the other problems
};

// Applies the request to `document`; `scene` is the same file as loaded (its bounds give the
// defaults that depend on the model's size: contour spacing, bump scale, the projector).
// Every problem (an unknown setting or one the preset does not take, a value out of range, a
// material or mesh that does not exist, a mesh without the TEXCOORD_0 bump needs, an image that
// cannot be read) is found first and all are thrown in one InputError; the document is then
// unchanged. bump removes the material's normalTexture (the renderer refuses the two together).
struct PresetResult {
    std::vector<int> materials;     // the materials written
    std::vector<std::string> notes; // what else changed, for the user (a normalTexture removed)
};
PresetResult applyPreset(GltfDocument& document, const scene::Scene& scene, const PresetRequest& request);

} // namespace obscura::presets
