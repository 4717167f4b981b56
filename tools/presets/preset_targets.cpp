#include "preset_targets.h"

#include <algorithm>
#include <set>

namespace obscura::presets {
namespace {

const Json kEmptyArray = Json::array();

const Json& arrayOf(const Json& gltf, const char* key) {
    return gltf.contains(key) && gltf[key].is_array() ? gltf[key] : kEmptyArray;
}

int materialOf(const Json& primitive) {
    return primitive.contains("material") && primitive["material"].is_number_integer() ? primitive["material"].get<int>() : -1;
}

bool isIndex(const std::string& s) {
    return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// The indices of `array` that `key` names: an index, or every item of that name.
std::vector<int> lookUp(const Json& array, const std::string& key, const char* what, std::vector<std::string>& errors) {
    std::vector<int> found;
    if (isIndex(key)) {
        const size_t i = key.size() > 9 ? array.size() : std::stoul(key);
        if (i < array.size())
            found.push_back(int(i));
        else
            errors.push_back(std::string("--") + what + " " + key + ": the file has " + std::to_string(array.size()) + " " +
                             what +
                             (array.size() == 1             ? ""
                              : std::string(what) == "mesh" ? "es"
                                                            : "s") +
                             (array.empty() ? "" : " (0.." + std::to_string(array.size() - 1) + ")"));
        return found;
    }
    std::string names;
    for (size_t i = 0; i < array.size(); ++i) {
        const std::string name =
            array[i].contains("name") && array[i]["name"].is_string() ? array[i]["name"].get<std::string>() : "";
        if (name == key) found.push_back(int(i));
        if (!name.empty()) names += (names.empty() ? "" : ", ") + ("'" + name + "'");
    }
    if (found.empty())
        errors.push_back(std::string("--") + what + " '" + key + "': no " + what + " of that name (" +
                         (names.empty() ? std::string("none is named") : "named: " + names) + "; an index also works)");
    return found;
}

} // namespace

ResolvedTargets resolveTargets(const Json& gltf, const PresetTargets& targets, std::vector<std::string>& errors) {
    ResolvedTargets r;
    const Json& materials = arrayOf(gltf, "materials");
    const Json& meshes = arrayOf(gltf, "meshes");
    auto forEachPrimitive = [&](auto&& visit) {
        for (size_t m = 0; m < meshes.size(); ++m) {
            const Json& primitives = meshes[m].contains("primitives") ? meshes[m]["primitives"] : kEmptyArray;
            for (size_t p = 0; p < primitives.size(); ++p) visit(PrimitiveRef{int(m), int(p)}, primitives[p]);
        }
    };
    std::set<int> chosen;
    if (targets.materials.empty() && targets.meshes.empty()) {
        for (size_t i = 0; i < materials.size(); ++i) chosen.insert(int(i));
        forEachPrimitive([&](PrimitiveRef ref, const Json& primitive) {
            r.primitives.push_back(ref);
            if (materialOf(primitive) < 0) r.copies[-1].push_back(ref);
        });
        r.materials.assign(chosen.begin(), chosen.end());
        return r;
    }
    for (const auto& key : targets.materials)
        for (int i : lookUp(materials, key, "material", errors)) chosen.insert(i);
    std::set<int> namedMeshes;
    for (const auto& key : targets.meshes)
        for (int i : lookUp(meshes, key, "mesh", errors)) namedMeshes.insert(i);
    // A material shared with a primitive outside the named meshes is copied for them.
    std::set<int> usedOutside;
    forEachPrimitive([&](PrimitiveRef ref, const Json& primitive) {
        if (!namedMeshes.count(ref.mesh)) usedOutside.insert(materialOf(primitive));
    });
    forEachPrimitive([&](PrimitiveRef ref, const Json& primitive) {
        const int material = materialOf(primitive);
        if (chosen.count(material)) {
            r.primitives.push_back(ref);
        } else if (namedMeshes.count(ref.mesh)) {
            r.primitives.push_back(ref);
            if (material < 0 || usedOutside.count(material))
                r.copies[material].push_back(ref);
            else
                chosen.insert(material);
        }
    });
    r.materials.assign(chosen.begin(), chosen.end());
    return r;
}

std::vector<int> commitTargets(Json& gltf, const ResolvedTargets& resolved) {
    std::vector<int> written = resolved.materials;
    // Copies in material order, the primitives without a material last.
    std::vector<std::pair<int, std::vector<PrimitiveRef>>> order;
    for (const auto& entry : resolved.copies)
        if (entry.first >= 0) order.push_back(entry);
    if (resolved.copies.count(-1)) order.emplace_back(-1, resolved.copies.at(-1));
    for (const auto& [original, primitives] : order) {
        Json material = Json::object();
        if (original >= 0) {
            material = gltf["materials"][size_t(original)];
            const std::string name = material.contains("name") && material["name"].is_string()
                                         ? material["name"].get<std::string>()
                                         : "material " + std::to_string(original);
            material["name"] = name + " (copy)";
        } else {
            material["name"] = "default material"; // glTF's defaults: an empty material is the same
        }
        Json& materials = arrayMember(gltf, "materials");
        materials.push_back(material);
        const int index = int(materials.size() - 1);
        for (const auto& ref : primitives)
            gltf["meshes"][size_t(ref.mesh)]["primitives"][size_t(ref.primitive)]["material"] = index;
        written.push_back(index);
    }
    return written;
}

} // namespace obscura::presets
