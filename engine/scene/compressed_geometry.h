#pragma once
// Compressed geometry: KHR_draco_mesh_compression (libdraco) and EXT_meshopt_compression
// (meshoptimizer's decoders, every mode and filter), decoded into plain glTF buffers so the
// accessor reader applies the same bounds checks to decoded data as to stored data.
//
// Two steps around tinygltf, which does not know these extensions and would refuse the files:
// prepare() rewrites the JSON before tinygltf parses it (Draco primitives lose their index
// accessor, which has no bufferView by design; meshopt's data-less fallback buffers become a
// stub), and decode() fills the model afterwards, charging every decoded byte to the budget.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace tinygltf {
class Model;
}

namespace obscura::scene {

struct DracoPrimitive {
    int mesh = 0, primitive = 0;
    int indices = -1;                                    // the index accessor (taken out of the JSON tinygltf sees)
    int bufferView = -1;                                 // the compressed stream
    std::vector<std::pair<std::string, int>> attributes; // glTF attribute name -> Draco unique id
};

struct MeshoptView {
    int view = 0;   // the bufferView the decoded bytes fill
    int buffer = 0; // where the compressed bytes are
    uint64_t byteOffset = 0, byteLength = 0;
    uint64_t byteStride = 0, count = 0;
    std::string mode, filter; // ATTRIBUTES / TRIANGLES / INDICES; NONE / OCTAHEDRAL / QUATERNION / EXPONENTIAL
};

struct CompressedParts {
    std::vector<DracoPrimitive> draco;
    std::vector<MeshoptView> meshopt;
    std::vector<std::pair<int, uint64_t>> stubBuffers; // fallback buffers: index, declared byteLength
    bool empty() const { return draco.empty() && meshopt.empty() && stubBuffers.empty(); }
};

// Reads and checks the extensions' JSON (errors name the JSON path) and rewrites `doc` for
// tinygltf. `name` names the file in messages.
CompressedParts prepareCompressed(nlohmann::json& doc, const std::string& name);

// Decodes every compressed stream into `model`; `budget` is the memory budget left in bytes.
void decodeCompressed(tinygltf::Model& model, const CompressedParts& parts, uint64_t& budget, const std::string& name);

// The document's bytes again with `json` as its JSON (a .glb keeps its BIN chunk).
std::vector<unsigned char> replaceJson(const std::vector<unsigned char>& bytes, bool binary, const std::string& json);

} // namespace obscura::scene
