#pragma once
// The OBSCURA_* extensions' JSON Schemas (docs/extensions/NAME/schema/, draft-07), embedded at
// build time (cmake/EmbedSchemas.cmake) and checked with valijson before an extension is parsed.
#include <map>
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace obscura::scene {

// Extension name ("OBSCURA_texgen", ...) -> its schema's text.
const std::map<std::string, std::string>& embeddedExtensionSchemas();

// Checks `value`, the object of `extension` at JSON path `path` (e.g.
// "materials[2].extensions.OBSCURA_texgen"), against the extension's schema; throws one
// InputError listing every error, each with its JSON path, the rule and the value.
void validateExtension(const nlohmann::json& value, const std::string& extension, const std::string& path);

} // namespace obscura::scene
