#pragma once
// Which glTF extensions the loader implements, which it refuses and why. The check runs on
// the parsed JSON before anything else looks at the document (before tinygltf parses buffers,
// whose own checks would otherwise reject compressed files with unrelated messages).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace obscura::scene {

// The extensions this loader implements (anything else in extensionsRequired is refused).
const std::vector<std::string>& implementedExtensions();

// Why an extension the loader does not implement is refused ("" if it has no known reason).
std::string refusalReason(const std::string& extension);

// extensionsRequired: every entry must be implemented. extensionsUsed: an entry that is not
// implemented and changes what is drawn is refused by name too; one whose omission draws the
// same picture (metadata, or textures with a PNG/JPEG fallback) is named in a warning.
// Throws InputError naming the file (`name`), the JSON path and the extension.
void checkExtensions(const nlohmann::json& doc, const std::string& name);

// Images named only by the source of an optional texture extension that is not implemented
// (KHR_texture_basisu with a PNG fallback): never decoded, never drawn.
std::vector<int> imagesOfIgnoredTextureExtensions(const nlohmann::json& doc);

// The image media types a document may use: PNG and JPEG, and WebP with EXT_texture_webp,
// and those of the ignored texture extensions it lists in extensionsUsed.
bool allowedImageMediaType(const nlohmann::json& doc, const std::string& mediaType);

} // namespace obscura::scene
