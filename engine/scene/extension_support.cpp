#include "scene/extension_support.h"

#include <algorithm>
#include <map>

#include "util/error.h"
#include "util/log.h"

namespace obscura::scene {
using nlohmann::json;

const std::vector<std::string>& implementedExtensions() {
    static const std::vector<std::string> list = {"KHR_lights_punctual",
                                                  "KHR_materials_unlit",
                                                  "KHR_texture_transform",
                                                  "KHR_mesh_quantization",
                                                  "KHR_draco_mesh_compression",
                                                  "EXT_meshopt_compression",
                                                  "EXT_texture_webp",
                                                  "EXT_mesh_gpu_instancing",
                                                  "OBSCURA_texgen",
                                                  "OBSCURA_bump",
                                                  "OBSCURA_texture_shading",
                                                  "OBSCURA_environment",
                                                  "KHR_materials_emissive_strength"};
    return list;
}

namespace {

const std::map<std::string, std::string>& refusals() {
    static const std::map<std::string, std::string> reasons = {
        {"KHR_texture_basisu", "KTX2 / Basis Universal textures: Debian 12 packages no KTX2 or Basis Universal "
                               "transcoder library to decode them with"},
        {"EXT_texture_avif", "AVIF textures are not decoded by this renderer"},
        {"MSFT_texture_dds", "DDS textures are not decoded by this renderer"},
        {"KHR_materials_pbrSpecularGlossiness", "the specular-glossiness material model is not implemented"},
        {"KHR_materials_clearcoat", "clearcoat is not implemented by the lighting model"},
        {"KHR_materials_transmission", "transmission is not implemented by the lighting model"},
        {"KHR_materials_volume", "volume is not implemented by the lighting model"},
        {"KHR_materials_ior", "index of refraction is not implemented by the lighting model"},
        {"KHR_materials_specular", "the specular extension is not implemented by the lighting model"},
        {"KHR_materials_sheen", "sheen is not implemented by the lighting model"},
        {"KHR_materials_iridescence", "iridescence is not implemented by the lighting model"},
        {"KHR_materials_anisotropy", "anisotropy is not implemented by the lighting model"},
        {"KHR_materials_dispersion", "dispersion is not implemented by the lighting model"},
        {"KHR_materials_diffuse_transmission", "diffuse transmission is not implemented by the lighting model"},
        {"EXT_lights_image_based", "image-based lights are not implemented (OBSCURA_environment gives maps)"},
        {"KHR_meshopt_compression", "only the EXT_meshopt_compression form of meshopt compression is decoded"},
    };
    return reasons;
}

// Extensions whose absence draws the same picture: metadata, or what a still image shows
// without it (the default material variant, the rest pose).
bool harmlessToIgnore(const std::string& extension) {
    static const std::vector<std::string> list = {"KHR_xmp_json_ld", "KHR_xmp", "KHR_animation_pointer",
                                                  "KHR_materials_variants"};
    return std::find(list.begin(), list.end(), extension) != list.end();
}

// Texture-format extensions that sit beside a texture's PNG/JPEG `source`: optional ones
// fall back to that image, so they draw the same picture when every texture has one.
bool hasTextureFallback(const std::string& extension) {
    return extension == "KHR_texture_basisu" || extension == "EXT_texture_avif" || extension == "MSFT_texture_dds";
}

bool implemented(const std::string& extension) {
    const auto& list = implementedExtensions();
    return std::find(list.begin(), list.end(), extension) != list.end();
}

std::string refusal(const std::string& extension) {
    const std::string reason = refusalReason(extension);
    return "\"" + extension + "\" is not supported by this renderer" + (reason.empty() ? std::string() : " (" + reason + ")");
}

std::vector<std::string> stringList(const json& doc, const char* key, const std::string& name) {
    std::vector<std::string> out;
    if (!doc.contains(key)) return out;
    const json& list = doc[key];
    if (!list.is_array()) throw InputError(name + ": " + key + ": expected an array of extension names");
    for (size_t i = 0; i < list.size(); ++i) {
        if (!list[i].is_string())
            throw InputError(name + ": " + key + "[" + std::to_string(i) + "]: expected an extension name (a string)");
        out.push_back(list[i].get<std::string>());
    }
    return out;
}

} // namespace

std::string refusalReason(const std::string& extension) {
    auto it = refusals().find(extension);
    return it == refusals().end() ? std::string() : it->second;
}

void checkExtensions(const json& doc, const std::string& name) {
    const std::vector<std::string> required = stringList(doc, "extensionsRequired", name);
    for (size_t i = 0; i < required.size(); ++i)
        if (!implemented(required[i]))
            throw InputError(name + ": extensionsRequired[" + std::to_string(i) + "]: " + refusal(required[i]));

    const std::vector<std::string> used = stringList(doc, "extensionsUsed", name);
    for (size_t i = 0; i < used.size(); ++i) {
        const std::string& extension = used[i];
        if (implemented(extension)) continue;
        const std::string where = name + ": extensionsUsed[" + std::to_string(i) + "]: ";
        if (harmlessToIgnore(extension)) {
            warnOnce(name + extension, where + "\"" + extension + "\" is ignored (it does not change a still image)");
            continue;
        }
        if (hasTextureFallback(extension)) {
            // Optional: every texture that uses it must name a PNG/JPEG source to fall back to.
            const json* textures = doc.contains("textures") && doc["textures"].is_array() ? &doc["textures"] : nullptr;
            for (size_t t = 0; textures && t < textures->size(); ++t) {
                const json& texture = (*textures)[t];
                if (!texture.is_object() || !texture.contains("extensions") || !texture["extensions"].is_object() ||
                    !texture["extensions"].contains(extension))
                    continue;
                if (!texture.contains("source"))
                    throw InputError(name + ": textures[" + std::to_string(t) + "]: " + refusal(extension) +
                                     ", and the texture has no PNG/JPEG \"source\" to fall back to");
            }
            warnOnce(name + extension, where + refusal(extension) + "; drawing each texture's PNG/JPEG fallback instead");
            continue;
        }
        throw InputError(where + refusal(extension) + ", and ignoring it would change what is drawn" +
                         (refusalReason(extension).empty() ? " (an extension this renderer does not know)" : ""));
    }
}

std::vector<int> imagesOfIgnoredTextureExtensions(const json& doc) {
    std::vector<int> out;
    if (!doc.contains("textures") || !doc["textures"].is_array()) return out;
    for (const json& texture : doc["textures"]) {
        if (!texture.is_object() || !texture.contains("extensions") || !texture["extensions"].is_object()) continue;
        for (const auto& [extension, value] : texture["extensions"].items())
            if (hasTextureFallback(extension) && value.is_object() && value.contains("source") &&
                value["source"].is_number_integer())
                out.push_back(value["source"].get<int>());
    }
    return out;
}

bool allowedImageMediaType(const json& doc, const std::string& mediaType) {
    if (mediaType == "image/png" || mediaType == "image/jpeg") return true;
    const std::vector<std::string> used = doc.contains("extensionsUsed") && doc["extensionsUsed"].is_array()
                                              ? stringList(doc, "extensionsUsed", "")
                                              : std::vector<std::string>();
    auto uses = [&](const char* e) { return std::find(used.begin(), used.end(), e) != used.end(); };
    return (mediaType == "image/webp" && uses("EXT_texture_webp")) || (mediaType == "image/ktx2" && uses("KHR_texture_basisu")) ||
           (mediaType == "image/avif" && uses("EXT_texture_avif")) ||
           (mediaType == "image/vnd-ms.dds" && uses("MSFT_texture_dds"));
}

} // namespace obscura::scene
