#pragma once
// Which materials a preset writes, from the names and indices the user gave (presets.h's
// PresetTargets): found and checked first, errors collected, then committed (copies of shared
// materials, a material for primitives that have none).
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "gltf_document.h"
#include "presets.h"

namespace obscura::presets {

struct PrimitiveRef {
    int mesh = 0, primitive = 0;
};

struct ResolvedTargets {
    std::vector<int> materials;                      // existing materials written as they are
    std::map<int, std::vector<PrimitiveRef>> copies; // material (-1: none) -> the primitives that get a copy of it
    std::vector<PrimitiveRef> primitives;            // every primitive that will show the preset
};

ResolvedTargets resolveTargets(const Json& gltf, const PresetTargets& targets, std::vector<std::string>& errors);
// Makes the copies and returns every material index to write.
std::vector<int> commitTargets(Json& gltf, const ResolvedTargets& resolved);

} // namespace obscura::presets
