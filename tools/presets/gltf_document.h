#pragma once
// A glTF file as its JSON and, for a GLB, its binary chunk: read, edited as JSON (every member
// kept in the file's order, so extensions, extras and unknown fields survive) and written back
// in the container it came in. The presets (presets.h) edit it; nothing here knows them.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace obscura::presets {

using Json = nlohmann::ordered_json;

struct GltfDocument {
    Json json;
    bool glb = false;
    std::vector<uint8_t> binaryChunk; // GLB only: buffers[0]'s bytes (empty: the file has none)
    std::string name;                 // for messages: the file it was read from
    std::filesystem::path folder;     // where its relative URIs resolve
};

// Throws InputError naming the file and what is wrong with its container or JSON.
GltfDocument readGltfDocument(const std::filesystem::path& file);
GltfDocument parseGltfDocument(const std::vector<uint8_t>& bytes, const std::string& name, const std::filesystem::path& folder);

// The file's bytes: JSON text for a .gltf, the GLB container (JSON chunk padded with spaces, binary
// chunk with zeros, buffers[0].byteLength kept equal to the chunk) for a .glb.
std::vector<uint8_t> serializeGltfDocument(const GltfDocument& document);
// Written atomically (temp + rename); IoError when it cannot be.
void writeGltfDocument(const GltfDocument& document, const std::filesystem::path& file);

// Rewrites the relative URIs of buffers and images so that they name the same files from `folder`
// (where the document will be written); a file outside `folder` is embedded as a data URI, since
// renderers confine URIs to the scene's folder. Returns the files embedded.
std::vector<std::string> relocateGltfDocument(GltfDocument& document, const std::filesystem::path& folder);

// Adds an image from encoded bytes (PNG or JPEG, by their magic): in a GLB with a binary chunk,
// as a buffer view appended to it; otherwise as a data URI. Returns the image's index.
int addImage(GltfDocument& document, const std::vector<uint8_t>& encoded, const std::string& name);
// Adds a texture of `image` with a new sampler (glTF wrap and filter enums); returns its index.
int addTexture(GltfDocument& document, int image, int wrap, int minFilter, int magFilter);
// Adds `extension` to extensionsUsed if it is not there.
void useExtension(GltfDocument& document, const std::string& extension);
// The member `key` of `object` as an array (created empty if absent).
Json& arrayMember(Json& object, const std::string& key);

} // namespace obscura::presets
