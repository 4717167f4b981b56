#pragma once
// The checks a scene file passes before tinygltf parses it: the .glb container (magic,
// version, lengths), the JSON text (well-formed, nesting depth), and every URI it names
// (confinement to the scene's folder, data URI media types, files that exist). Each failure
// is an InputError naming the file, the JSON path and what is wrong; tinygltf's own
// messages are vaguer and some of its paths (deeply nested values) recurse without bound.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace obscura::scene {

struct InputGuard {
    std::string name;                           // the file, as messages name it
    std::filesystem::path folder;               // the scene's folder (canonical)
    std::vector<std::filesystem::path> allowed; // canonical folders URIs may reach (folder first)
    uint64_t maxFileBytes = uint64_t(2) << 30;  // per external file
    int maxJsonDepth = 64;

    // The JSON text of `bytes`: the whole file, or a .glb's JSON chunk after the container
    // is checked. `binary`: the bytes are a .glb (by magic or by the .glb file extension).
    std::string jsonText(const std::vector<unsigned char>& bytes, bool binary) const;
    // Parses the JSON, checks its extensions first (engine/scene/extension_support.h), then
    // buffers[].uri and images[].uri/mimeType. Returns the parsed document.
    nlohmann::json checkDocument(const std::string& json) const;
    // The file a relative URI names, after percent-decoding, if it lies inside an allowed
    // folder once symlinks are resolved; throws otherwise. `where` is the JSON path.
    std::filesystem::path resolveUri(const std::string& uri, const std::string& where) const;
};

bool isInsideFolder(const std::filesystem::path& file, const std::filesystem::path& folder);
std::string percentDecode(const std::string& uri);

// The image formats the loader decodes, by magic bytes: PNG and JPEG (glTF's), and Radiance
// .hdr (for OBSCURA_environment equirect sources). Returns nullptr for anything else.
const char* imageFormatOf(const unsigned char* bytes, size_t size);
// A PNG's width and height from its IHDR chunk; false if the bytes are not a PNG.
bool pngDeclaredSize(const unsigned char* bytes, size_t size, uint32_t* width, uint32_t* height);

} // namespace obscura::scene
