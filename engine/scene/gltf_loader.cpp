#include "scene/gltf_loader.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <set>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>
#include <stb_image.h>
#include <tiny_gltf.h>

#include "scene/accessor_reader.h"
#include "scene/compressed_geometry.h"
#include "scene/data_uri.h"
#include "scene/extension_support.h"
#include "scene/geometry.h"
#include "scene/input_guard.h"
#include "scene/webp_image.h"
#include "util/error.h"
#include "util/log.h"

namespace obscura::scene {
namespace fs = std::filesystem;
using nlohmann::json;

const std::vector<std::string>& supportedExtensions() { return implementedExtensions(); }

const Material& materialOf(const Scene& scene, int index) {
    static const Material defaultMaterial;
    return index >= 0 && size_t(index) < scene.materials.size() ? scene.materials[index] : defaultMaterial;
}

namespace {

// tinygltf's file system callbacks: URIs were already checked by InputGuard::checkDocument;
// the read callback checks again (resolving symlinks), so no path tinygltf builds itself can
// escape. No shell expansion anywhere.
// tinygltf joins the base folder and a URI with a '/', so an absolute URI arrives as
// "FOLDER//abs/path": undo that, so absolute URIs inside --allow-outside folders work.
fs::path untangle(const std::string& path, const InputGuard& guard) {
    const std::string prefix = guard.folder.string() + "//";
    return path.rfind(prefix, 0) == 0 ? fs::path(path.substr(prefix.size() - 1)) : fs::path(path);
}

// What the file callbacks may read: the files InputGuard allows, and the decoded data URIs.
struct FileAccess {
    const InputGuard& guard;
    const DataUriPayloads& payloads;

    // The decoded bytes if `path` is the scene's folder joined with a stand-in URI.
    const std::vector<unsigned char>* inMemory(const std::string& path) const {
        const std::string folder = guard.folder.string();
        if (payloads.empty() || path.rfind(folder, 0) != 0) return nullptr;
        size_t at = folder.size();
        if (at < path.size() && path[at] == '/') ++at;
        return payloads.find(path.substr(at));
    }
};

bool readConfined(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
    const auto& access = *static_cast<const FileAccess*>(user);
    if (const auto* bytes = access.inMemory(path)) {
        *out = *bytes;
        return true;
    }
    const InputGuard& guard = access.guard;
    std::error_code ec;
    const fs::path real = fs::weakly_canonical(untangle(path, guard), ec);
    if (ec) {
        *err = "cannot resolve '" + path + "': " + ec.message();
        return false;
    }
    const bool ok = std::any_of(guard.allowed.begin(), guard.allowed.end(),
                                [&](const fs::path& folder) { return isInsideFolder(real, folder); });
    if (!ok) {
        *err = "'" + path + "' is outside the scene's folder (pass --allow-outside FOLDER to permit it)";
        return false;
    }
    const uint64_t size = fs::is_regular_file(real, ec) ? fs::file_size(real, ec) : 0;
    if (ec || size > guard.maxFileBytes) {
        *err = "cannot read '" + path + "' (not a regular file, or larger than " + std::to_string(guard.maxFileBytes) + " bytes)";
        return false;
    }
    std::ifstream in(real, std::ios::binary);
    if (!in) {
        *err = "cannot read '" + path + "'";
        return false;
    }
    out->assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return true;
}

bool fileExists(const std::string& path, void* user) {
    const auto& access = *static_cast<const FileAccess*>(user);
    std::error_code ec;
    return access.inMemory(path) || fs::is_regular_file(untangle(path, access.guard), ec);
}
std::string expandNothing(const std::string& path, void*) { return path; }
bool writeNothing(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    *err = "writing is not supported";
    return false;
}

struct ImageLimits {
    uint32_t maxDimension;
    uint64_t maxPixels;
    uint64_t budget;            // bytes left for decoded images
    std::vector<int> undecoded; // images of ignored texture extensions (a PNG/JPEG fallback is drawn)
};

bool decodeWebpImage(tinygltf::Image* image, const std::string& name, std::string* err, const unsigned char* bytes, size_t size,
                     ImageLimits* limits) {
    uint32_t w = 0, h = 0;
    if (!webpDeclaredSize(bytes, size, &w, &h)) {
        *err = name + ": cannot decode WebP (no valid header)";
        return false;
    }
    if (w > limits->maxDimension || h > limits->maxDimension || uint64_t(w) * h > limits->maxPixels) {
        *err = name + ": declared size " + std::to_string(w) + "x" + std::to_string(h) + " exceeds the limit (" +
               std::to_string(limits->maxDimension) + " per side, " + std::to_string(limits->maxPixels) + " pixels)";
        return false;
    }
    const uint64_t decodedBytes = uint64_t(w) * h * 4;
    if (decodedBytes > limits->budget) {
        *err = name + ": " + std::to_string(w) + "x" + std::to_string(h) + " decodes to " + std::to_string(decodedBytes >> 20) +
               " MiB, beyond the memory budget left (" + std::to_string(limits->budget >> 20) + " MiB; --memory-budget)";
        return false;
    }
    limits->budget -= decodedBytes;
    if (!decodeWebp(bytes, size, w, h, &image->image)) {
        *err = name + ": cannot decode WebP (corrupt or truncated bitstream)";
        return false;
    }
    image->width = int(w);
    image->height = int(h);
    image->component = 4;
    image->bits = 8;
    image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    return true;
}

// Decodes PNG/JPEG to RGBA8 and Radiance .hdr to RGBA32F, after checking the declared size.
bool decodeImage(tinygltf::Image* image, const int index, std::string* err, std::string*, int, int, const unsigned char* bytes,
                 int size, void* user) {
    auto* limits = static_cast<ImageLimits*>(user);
    const std::string name = "images[" + std::to_string(index) + "]";
    int w = 0, h = 0, comp = 0;
    // Only the formats glTF allows (and .hdr for environments): stb's other decoders (GIF,
    // BMP, PSD, TGA, PIC, PNM) are not exposed to input files.
    const char* format = imageFormatOf(bytes, size_t(std::max(size, 0)));
    if (isWebp(bytes, size_t(std::max(size, 0)))) return decodeWebpImage(image, name, err, bytes, size_t(size), limits);
    if (!format && std::count(limits->undecoded.begin(), limits->undecoded.end(), index)) return true; // never drawn
    if (!format) {
        *err = name + ": not a PNG, JPEG, WebP or Radiance HDR image (by its first bytes)";
        return false;
    }
    // PNG: the header's size first (stb refuses very large ones with a vaguer message).
    uint32_t declaredW = 0, declaredH = 0;
    if (pngDeclaredSize(bytes, size_t(size), &declaredW, &declaredH) &&
        (declaredW > limits->maxDimension || declaredH > limits->maxDimension ||
         uint64_t(declaredW) * declaredH > limits->maxPixels)) {
        *err = name + ": declared size " + std::to_string(declaredW) + "x" + std::to_string(declaredH) + " exceeds the limit (" +
               std::to_string(limits->maxDimension) + " per side, " + std::to_string(limits->maxPixels) + " pixels)";
        return false;
    }
    if (!stbi_info_from_memory(bytes, size, &w, &h, &comp)) {
        *err = name + ": cannot decode (" + std::string(stbi_failure_reason() ? stbi_failure_reason() : "unknown format") + ")";
        return false;
    }
    if (w <= 0 || h <= 0 || uint32_t(w) > limits->maxDimension || uint32_t(h) > limits->maxDimension ||
        uint64_t(w) * uint64_t(h) > limits->maxPixels) {
        *err = name + ": declared size " + std::to_string(w) + "x" + std::to_string(h) + " exceeds the limit (" +
               std::to_string(limits->maxDimension) + " per side, " + std::to_string(limits->maxPixels) + " pixels)";
        return false;
    }
    const bool hdr = stbi_is_hdr_from_memory(bytes, size);
    const uint64_t decodedBytes = uint64_t(w) * uint64_t(h) * (hdr ? 16 : 4);
    if (decodedBytes > limits->budget) {
        *err = name + ": " + std::to_string(w) + "x" + std::to_string(h) + " decodes to " + std::to_string(decodedBytes >> 20) +
               " MiB, beyond the memory budget left (" + std::to_string(limits->budget >> 20) + " MiB; --memory-budget)";
        return false;
    }
    limits->budget -= decodedBytes;
    if (hdr) {
        float* data = stbi_loadf_from_memory(bytes, size, &w, &h, &comp, 4);
        if (!data) {
            *err = name + ": cannot decode HDR image (" + std::string(stbi_failure_reason()) + ")";
            return false;
        }
        image->image.assign(reinterpret_cast<unsigned char*>(data), reinterpret_cast<unsigned char*>(data) + size_t(w) * h * 16);
        stbi_image_free(data);
        image->bits = 32;
        image->pixel_type = TINYGLTF_COMPONENT_TYPE_FLOAT;
    } else {
        unsigned char* data = stbi_load_from_memory(bytes, size, &w, &h, &comp, 4);
        if (!data) {
            *err = name + ": cannot decode (" + std::string(stbi_failure_reason()) + ")";
            return false;
        }
        image->image.assign(data, data + size_t(w) * h * 4);
        stbi_image_free(data);
        image->bits = 8;
        image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    }
    image->width = w;
    image->height = h;
    image->component = 4;
    return true;
}

struct Loader {
    const tinygltf::Model& model;
    std::string file;
    Scene& scene;
    uint64_t budgetLeft; // bytes the decoded geometry may still take
    std::vector<int> undecodedImages;

    // Charged before each allocation whose size the file controls.
    void charge(uint64_t bytes, const std::string& where) {
        if (bytes > budgetLeft)
            fail(where, "needs " + std::to_string(bytes >> 20) + " MiB, beyond the memory budget left (" +
                            std::to_string(budgetLeft >> 20) + " MiB; --memory-budget)");
        budgetLeft -= bytes;
    }
    // An accessor decodes to count x components floats (or indices).
    void chargeAccessor(int index, const std::string& where) {
        if (index < 0 || size_t(index) >= model.accessors.size()) return; // the reader reports it
        const int components = accessorComponents(model, index, file + ": " + where);
        if (model.accessors[index].count > budgetLeft) charge(model.accessors[index].count, where); // fails, no overflow
        charge(uint64_t(model.accessors[index].count) * uint64_t(components) * 4, where);
    }

    [[noreturn]] void fail(const std::string& where, const std::string& what) const {
        throw InputError(file + ": " + where + ": " + what);
    }

    json extensionsOf(const std::string& raw, const std::string& where) const {
        if (raw.empty()) return json::object();
        try {
            return json::parse(raw);
        } catch (const json::exception& e) {
            fail(where + ".extensions", e.what());
        }
    }

    void checkFinite(const float* v, size_t n, const std::string& where) const {
        for (size_t i = 0; i < n; ++i)
            if (!std::isfinite(v[i])) fail(where, "contains NaN or Inf (value " + std::to_string(i) + ")");
    }

    // double -> float without undefined behaviour: out of range gives +-Inf (which checkFinite
    // then refuses where it matters) instead of whatever the conversion does.
    static float narrow(double v) {
        if (v > double(std::numeric_limits<float>::max())) return std::numeric_limits<float>::infinity();
        if (v < -double(std::numeric_limits<float>::max())) return -std::numeric_limits<float>::infinity();
        return float(v);
    }

    int checkIndex(int index, size_t size, const std::string& where, const char* what) const {
        if (index < 0 || size_t(index) >= size)
            fail(where,
                 std::string(what) + " " + std::to_string(index) + " does not exist (there are " + std::to_string(size) + ")");
        return index;
    }

    TextureRef textureRef(const tinygltf::TextureInfo& info, const std::string& where) const {
        TextureRef ref;
        if (info.index < 0) return ref;
        ref.texture = checkIndex(info.index, model.textures.size(), where + ".index", "texture");
        ref.texCoord = info.texCoord;
        json ext = extensionsOf(info.extensions_json_string, where);
        if (ext.contains("KHR_texture_transform")) ref.uvTransform = textureTransform(ext["KHR_texture_transform"], where);
        return ref;
    }
    static tinygltf::TextureInfo occlusionInfo(const tinygltf::OcclusionTextureInfo& info) {
        tinygltf::TextureInfo t;
        t.index = info.index;
        t.texCoord = info.texCoord;
        t.extensions_json_string = info.extensions_json_string;
        return t;
    }
    TextureRef textureRef(const tinygltf::NormalTextureInfo& info, const std::string& where) const {
        tinygltf::TextureInfo t;
        t.index = info.index;
        t.texCoord = info.texCoord;
        t.extensions_json_string = info.extensions_json_string;
        return textureRef(t, where);
    }

    // KHR_texture_transform: uv' = T * R * S * uv (the extension's matrix order). R turns
    // (1,0) to (cos, -sin): the rotation that makes the extension's example ("offset [0, 1],
    // rotation pi/2, scale [0.5, 0.5] uses the lower left quadrant") come out right.
    glm::mat3 textureTransform(const json& t, const std::string& where) const {
        const std::string path = where + ".extensions.KHR_texture_transform";
        if (!t.is_object()) fail(path, "expected an object");
        auto num = [&](const json& v, const std::string& w) {
            if (!v.is_number() || !std::isfinite(v.get<double>()) ||
                std::fabs(v.get<double>()) > double(std::numeric_limits<float>::max()))
                fail(w, "expected a finite number (within the float range)");
            return v.get<float>();
        };
        auto vec2 = [&](const char* key, glm::vec2 fallback) {
            if (!t.contains(key)) return fallback;
            const json& v = t[key];
            if (!v.is_array() || v.size() != 2) fail(path + "." + key, "expected [x, y]");
            return glm::vec2(num(v[0], path + "." + key + "[0]"), num(v[1], path + "." + key + "[1]"));
        };
        const glm::vec2 offset = vec2("offset", glm::vec2(0)), scale = vec2("scale", glm::vec2(1));
        const float rotation = t.contains("rotation") ? num(t["rotation"], path + ".rotation") : 0.0f;
        if (t.contains("texCoord")) warnOnce("texcoord-override", file + ": KHR_texture_transform.texCoord is ignored");
        const float c = std::cos(rotation), s = std::sin(rotation);
        glm::mat3 T(1, 0, 0, 0, 1, 0, offset.x, offset.y, 1);
        glm::mat3 R(c, -s, 0, s, c, 0, 0, 0, 1);
        glm::mat3 S(scale.x, 0, 0, 0, scale.y, 0, 0, 0, 1);
        return T * R * S;
    }

    void loadMaterials() {
        for (size_t i = 0; i < model.materials.size(); ++i) {
            const auto& m = model.materials[i];
            const std::string where = "materials[" + std::to_string(i) + "]";
            Material out;
            out.name = m.name;
            const auto& pbr = m.pbrMetallicRoughness;
            for (int c = 0; c < 4 && c < int(pbr.baseColorFactor.size()); ++c)
                out.baseColorFactor[c] = narrow(pbr.baseColorFactor[c]);
            checkFinite(&out.baseColorFactor[0], 4, where + ".pbrMetallicRoughness.baseColorFactor");
            out.baseColorTexture = textureRef(pbr.baseColorTexture, where + ".pbrMetallicRoughness.baseColorTexture");
            out.metallic = float(std::clamp(pbr.metallicFactor, 0.0, 1.0));
            out.roughness = float(std::clamp(pbr.roughnessFactor, 0.0, 1.0));
            for (int c = 0; c < 3 && c < int(m.emissiveFactor.size()); ++c) out.emissiveFactor[c] = narrow(m.emissiveFactor[c]);
            out.metallicRoughnessTexture =
                textureRef(pbr.metallicRoughnessTexture, where + ".pbrMetallicRoughness.metallicRoughnessTexture");
            out.normalTexture = textureRef(m.normalTexture, where + ".normalTexture");
            out.normalScale = narrow(m.normalTexture.scale);
            out.occlusionTexture = textureRef(occlusionInfo(m.occlusionTexture), where + ".occlusionTexture");
            out.occlusionStrength = float(std::clamp(m.occlusionTexture.strength, 0.0, 1.0));
            out.emissiveTexture = textureRef(m.emissiveTexture, where + ".emissiveTexture");
            if (m.alphaMode == "MASK")
                out.alphaMode = AlphaMode::Mask;
            else if (m.alphaMode == "BLEND")
                out.alphaMode = AlphaMode::Blend;
            else if (m.alphaMode == "OPAQUE" || m.alphaMode.empty())
                out.alphaMode = AlphaMode::Opaque;
            else
                fail(where + ".alphaMode", "expected OPAQUE, MASK or BLEND, got \"" + m.alphaMode + "\"");
            out.alphaCutoff = narrow(m.alphaCutoff);
            checkFinite(&out.emissiveFactor[0], 3, where + ".emissiveFactor");
            checkFinite(&out.normalScale, 1, where + ".normalTexture.scale");
            checkFinite(&out.alphaCutoff, 1, where + ".alphaCutoff");
            out.doubleSided = m.doubleSided;

            json ext = extensionsOf(m.extensions_json_string, where);
            const std::string epath = where + ".extensions.";
            try {
                out.unlit = ext.contains("KHR_materials_unlit");
                if (ext.contains("KHR_materials_emissive_strength")) {
                    const json& e = ext["KHR_materials_emissive_strength"];
                    const std::string spath = epath + "KHR_materials_emissive_strength.emissiveStrength";
                    if (e.is_object() && e.contains("emissiveStrength")) {
                        const json& v = e["emissiveStrength"];
                        if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < 0 ||
                            v.get<double>() > double(std::numeric_limits<float>::max()))
                            throw InputError(spath + ": expected a finite number >= 0");
                        out.emissiveStrength = v.get<float>();
                    }
                }
                for (const auto& [name, value] : ext.items())
                    if (name.rfind("OBSCURA_", 0) == 0) scene.usesObscuraExtensions = true;
                if (ext.contains("OBSCURA_texgen")) out.texgen = parseTexgen(ext["OBSCURA_texgen"], epath + "OBSCURA_texgen");
                if (ext.contains("OBSCURA_bump")) out.bump = parseBump(ext["OBSCURA_bump"], epath + "OBSCURA_bump");
                if (ext.contains("OBSCURA_texture_shading"))
                    out.textureShading = parseTextureShading(ext["OBSCURA_texture_shading"], epath + "OBSCURA_texture_shading");
            } catch (const InputError& e) {
                throw InputError(file + ": " + e.what());
            }
            if (out.texgen && out.texgen->source.kind == TextureSourceKind::Texture2D)
                checkIndex(out.texgen->source.texture, model.textures.size(), epath + "OBSCURA_texgen.texture.index", "texture");
            if (out.texgen && out.texgen->source.kind == TextureSourceKind::Cube) {
                for (int f = 0; f < 6; ++f)
                    checkIndex(out.texgen->source.faces[f], model.images.size(),
                               epath + "OBSCURA_texgen.cubeTexture.faces[" + std::to_string(f) + "]", "image");
                if (out.texgen->source.cubeSampler >= 0)
                    checkIndex(out.texgen->source.cubeSampler, model.samplers.size(),
                               epath + "OBSCURA_texgen.cubeTexture.sampler", "sampler");
            }
            if (out.bump)
                checkIndex(out.bump->heightTexture, model.textures.size(), epath + "OBSCURA_bump.heightTexture.index", "texture");
            if (out.texgen && out.textureShading)
                fail(epath + "OBSCURA_texture_shading", "cannot be combined with OBSCURA_texgen on one material (both generate "
                                                        "texture coordinates for the one effect texture unit)");
            scene.materials.push_back(std::move(out));
        }
    }

    void loadTexturesAndImages() {
        for (size_t i = 0; i < model.samplers.size(); ++i) {
            const auto& s = model.samplers[i];
            Sampler out{s.magFilter, s.minFilter, s.wrapS, s.wrapT};
            const std::string where = "samplers[" + std::to_string(i) + "]";
            for (int wrap : {s.wrapS, s.wrapT})
                if (wrap != 33071 && wrap != 33648 && wrap != 10497) fail(where, "unknown wrap mode " + std::to_string(wrap));
            if (s.magFilter != -1 && s.magFilter != 9728 && s.magFilter != 9729)
                fail(where + ".magFilter", "unknown filter " + std::to_string(s.magFilter));
            if (s.minFilter != -1 && (s.minFilter < 9728 || s.minFilter > 9987 || (s.minFilter > 9729 && s.minFilter < 9984)))
                fail(where + ".minFilter", "unknown filter " + std::to_string(s.minFilter));
            scene.samplers.push_back(out);
        }
        for (size_t i = 0; i < model.textures.size(); ++i) {
            const auto& t = model.textures[i];
            const std::string where = "textures[" + std::to_string(i) + "]";
            Texture out;
            json ext = extensionsOf(t.extensions_json_string, where);
            if (ext.contains("EXT_texture_webp")) { // preferred to the PNG/JPEG fallback, if any
                const json& webp = ext["EXT_texture_webp"];
                const std::string path = where + ".extensions.EXT_texture_webp";
                if (!webp.is_object() || !webp.contains("source") || !webp["source"].is_number_integer())
                    fail(path, "expected { \"source\": IMAGE }");
                out.image = checkIndex(webp["source"].get<int>(), model.images.size(), path + ".source", "image");
            } else {
                if (t.source < 0) fail(where, "has no source image (and no EXT_texture_webp source)");
                out.image = checkIndex(t.source, model.images.size(), where + ".source", "image");
            }
            if (t.sampler >= 0) out.sampler = checkIndex(t.sampler, model.samplers.size(), where + ".sampler", "sampler");
            scene.textures.push_back(out);
        }
        for (size_t i = 0; i < model.images.size(); ++i) {
            const auto& img = model.images[i];
            const std::string where = "images[" + std::to_string(i) + "]";
            if (img.image.empty() && std::count(undecodedImages.begin(), undecodedImages.end(), int(i))) {
                Image placeholder; // a texture extension's image that is not drawn (its fallback is)
                placeholder.name = "undecoded " + where;
                placeholder.width = placeholder.height = 1;
                placeholder.rgba8 = {255, 255, 255, 255};
                scene.images.push_back(std::move(placeholder));
                continue;
            }
            if (img.image.empty() || img.width <= 0 || img.height <= 0) fail(where, "has no decoded pixels");
            Image out;
            out.name = img.name.empty() ? img.uri : img.name;
            out.width = uint32_t(img.width);
            out.height = uint32_t(img.height);
            if (img.bits == 32) {
                out.rgba32f.resize(size_t(img.width) * img.height * 4);
                std::memcpy(out.rgba32f.data(), img.image.data(), out.rgba32f.size() * 4);
                checkFinite(out.rgba32f.data(), out.rgba32f.size(), where);
            } else {
                out.rgba8 = img.image;
            }
            scene.images.push_back(std::move(out));
        }
    }

    // One attribute's floats, `comps` a vertex, finite and as many vertices as POSITION's `n`.
    std::vector<float> readAttribute(int accessor, int comps, size_t n, const std::string& path) {
        auto v = readAccessorFloats(model, accessor, comps, file + ": " + path);
        if (v.size() / size_t(comps) != n) fail(path, "count differs from POSITION's");
        checkFinite(v.data(), v.size(), path);
        return v;
    }

    // POSITION and the optional NORMAL, TEXCOORD_0, COLOR_0 and TANGENT into out.vertices; every
    // accessor charged to the budget before any is read. Returns NORMAL's accessor (-1: none).
    int readVertices(const tinygltf::Primitive& p, const std::string& where, Primitive& out) {
        auto attribute = [&](const char* name) -> int {
            auto it = p.attributes.find(name);
            return it == p.attributes.end() ? -1 : it->second;
        };
        const int position = attribute("POSITION");
        if (position < 0) fail(where, "has no POSITION attribute");
        const std::string apath = where + ".attributes.";
        for (const auto& [attributeName, accessor] : p.attributes) chargeAccessor(accessor, apath + attributeName);
        if (p.indices >= 0) chargeAccessor(p.indices, where + ".indices");
        if (size_t(position) < model.accessors.size()) // the vertex array, before any accessor is read
            charge(uint64_t(model.accessors[position].count) * sizeof(Vertex), apath + "POSITION");
        std::vector<float> pos = readAccessorFloats(model, position, 3, file + ": " + apath + "POSITION");
        checkFinite(pos.data(), pos.size(), apath + "POSITION");
        const size_t n = pos.size() / 3;
        out.vertices.resize(n);
        for (size_t i = 0; i < n; ++i) out.vertices[i].position = {pos[i * 3], pos[i * 3 + 1], pos[i * 3 + 2]};

        const int normal = attribute("NORMAL");
        if (normal >= 0) {
            auto v = readAttribute(normal, 3, n, apath + "NORMAL");
            for (size_t i = 0; i < n; ++i) out.vertices[i].normal = {v[i * 3], v[i * 3 + 1], v[i * 3 + 2]};
        }
        if (const int uv = attribute("TEXCOORD_0"); uv >= 0) {
            auto v = readAttribute(uv, 2, n, apath + "TEXCOORD_0");
            for (size_t i = 0; i < n; ++i) out.vertices[i].uv0 = {v[i * 2], v[i * 2 + 1]};
            out.hasTexcoords = true;
        }
        if (const int color = attribute("COLOR_0"); color >= 0) {
            const int comps = accessorComponents(model, color, file + ": " + apath + "COLOR_0");
            if (comps != 3 && comps != 4) fail(apath + "COLOR_0", "must be VEC3 or VEC4");
            auto v = readAttribute(color, comps, n, apath + "COLOR_0");
            for (size_t i = 0; i < n; ++i)
                out.vertices[i].color = {v[i * comps], v[i * comps + 1], v[i * comps + 2], comps == 4 ? v[i * comps + 3] : 1.0f};
            out.hasVertexColors = true;
        }
        if (const int tangent = attribute("TANGENT"); tangent >= 0) {
            auto v = readAttribute(tangent, 4, n, apath + "TANGENT");
            for (size_t i = 0; i < n; ++i) out.vertices[i].tangent = {v[i * 4], v[i * 4 + 1], v[i * 4 + 2], v[i * 4 + 3]};
            out.hasTangents = true;
        }
        return normal;
    }

    // The indices (or 0 .. n-1 without them), each below the vertex count, as a triangle list.
    void readIndices(const tinygltf::Primitive& p, const std::string& where, Primitive& out) {
        const size_t n = out.vertices.size();
        std::vector<uint32_t> indices;
        if (p.indices >= 0) {
            indices = readAccessorIndices(model, p.indices, file + ": " + where + ".indices");
            for (uint32_t index : indices)
                if (index >= n)
                    fail(where + ".indices", "index " + std::to_string(index) + " is past the vertex count " + std::to_string(n));
        } else {
            indices.resize(n);
            for (size_t i = 0; i < n; ++i) indices[i] = uint32_t(i);
        }
        // A strip or fan of k indices becomes 3 (k - 2) list indices.
        if (p.mode != 4) charge(uint64_t(indices.size()) * 3 * sizeof(uint32_t), where + ".indices");
        out.indices = triangulate(indices, p.mode);
    }

    // Flat normals where the file gives none, zero-length ones repaired, tangents where a bump or
    // normal texture needs them and the file gives none, and the bounds.
    void completeGeometry(const std::string& where, bool hasNormals, Primitive& out) {
        const std::string apath = where + ".attributes.";
        if (!hasNormals) {
            charge(uint64_t(out.indices.size()) * sizeof(Vertex), apath + "NORMAL (flat normals unshare the vertices)");
            makeFlatNormals(out);
        } else if (size_t fixed = repairZeroNormals(out)) {
            warnOnce(file + where + "zero-normals", file + ": " + apath + "NORMAL: " + std::to_string(fixed) +
                                                        " zero-length normals replaced by the adjacent face normals");
        }
        const Material& material = materialOf(scene, out.material);
        if (!out.hasTangents && (material.bump || material.normalTexture)) computeTangents(out);

        out.boundsMin = glm::vec3(INFINITY);
        out.boundsMax = glm::vec3(-INFINITY);
        for (const auto& v : out.vertices) {
            out.boundsMin = glm::min(out.boundsMin, v.position);
            out.boundsMax = glm::max(out.boundsMax, v.position);
        }
    }

    Primitive loadPrimitive(const tinygltf::Primitive& p, const std::string& where) {
        Primitive out;
        if (p.material >= 0) out.material = checkIndex(p.material, model.materials.size(), where + ".material", "material");
        const int normal = readVertices(p, where, out);
        readIndices(p, where, out);
        completeGeometry(where, normal >= 0, out);
        return out;
    }

    void loadMeshes() {
        for (size_t m = 0; m < model.meshes.size(); ++m) {
            Mesh mesh;
            mesh.name = model.meshes[m].name;
            for (size_t i = 0; i < model.meshes[m].primitives.size(); ++i) {
                const auto& p = model.meshes[m].primitives[i];
                const std::string where = "meshes[" + std::to_string(m) + "].primitives[" + std::to_string(i) + "]";
                if (p.mode != 4 && p.mode != 5 && p.mode != 6) {
                    if (p.mode < 0 || p.mode > 6) fail(where + ".mode", "unknown mode " + std::to_string(p.mode));
                    warnOnce(file + where,
                             file + ": " + where + ": points and lines are not rendered (mode " + std::to_string(p.mode) + ")");
                    continue;
                }
                Primitive prim = loadPrimitive(p, where);
                if (!prim.indices.empty()) mesh.primitives.push_back(std::move(prim));
            }
            scene.meshes.push_back(std::move(mesh));
        }
    }

    glm::mat4 localMatrix(const tinygltf::Node& node, const std::string& where) const {
        glm::dmat4 m(1.0);
        if (!node.matrix.empty()) {
            if (node.matrix.size() != 16) fail(where + ".matrix", "expected 16 numbers");
            for (int i = 0; i < 16; ++i) m[i / 4][i % 4] = node.matrix[i];
        } else {
            glm::dvec3 t(0), s(1);
            glm::dquat r(1, 0, 0, 0);
            // tinygltf keeps arrays of any length (found by the fuzzer: a heap over-read).
            if (!node.translation.empty() && node.translation.size() != 3) fail(where + ".translation", "expected 3 numbers");
            if (!node.rotation.empty() && node.rotation.size() != 4)
                fail(where + ".rotation", "expected 4 numbers (a quaternion x, y, z, w)");
            if (!node.scale.empty() && node.scale.size() != 3) fail(where + ".scale", "expected 3 numbers");
            if (!node.translation.empty()) t = {node.translation[0], node.translation[1], node.translation[2]};
            if (!node.rotation.empty()) r = glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
            if (!node.scale.empty()) s = {node.scale[0], node.scale[1], node.scale[2]};
            m = glm::translate(glm::dmat4(1.0), t) * glm::mat4_cast(r) * glm::scale(glm::dmat4(1.0), s);
        }
        glm::mat4 f;
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) f[c][r] = narrow(m[c][r]);
        checkFinite(glm::value_ptr(f), 16, where + " transform");
        return f;
    }

    // One node of the default scene, its parent's world matrix already known.
    void visitNode(int index, const glm::mat4& world) {
        const std::string nodePath = "nodes[" + std::to_string(index) + "]";
        const auto& node = model.nodes[index];
        if (node.mesh >= 0) {
            checkIndex(node.mesh, model.meshes.size(), nodePath + ".mesh", "mesh");
        }
        json ext = extensionsOf(node.extensions_json_string, nodePath);
        if (ext.contains("EXT_mesh_gpu_instancing")) {
            if (node.mesh < 0) fail(nodePath + ".extensions.EXT_mesh_gpu_instancing", "the node has no mesh to instance");
            addGpuInstances(index, world, ext["EXT_mesh_gpu_instancing"], nodePath + ".extensions.EXT_mesh_gpu_instancing");
        } else if (node.mesh >= 0) {
            scene.instances.push_back({node.mesh, index, world});
        }
        if (node.camera >= 0) {
            checkIndex(node.camera, model.cameras.size(), nodePath + ".camera", "camera");
            cameras.push_back({index, camera(model.cameras[node.camera], world, "cameras[" + std::to_string(node.camera) + "]")});
        }
        if (ext.contains("KHR_lights_punctual")) {
            const json& l = ext["KHR_lights_punctual"];
            if (!l.contains("light") || !l["light"].is_number_integer())
                fail(nodePath + ".extensions.KHR_lights_punctual", "expected { \"light\": N }");
            const int li = checkIndex(l["light"].get<int>(), model.lights.size(),
                                      nodePath + ".extensions.KHR_lights_punctual.light", "light");
            lights.push_back(
                {index, light(model.lights[li], world, "extensions.KHR_lights_punctual.lights[" + std::to_string(li) + "]")});
        }
    }
    // EXT_mesh_gpu_instancing: one instance per element of the TRANSLATION, ROTATION and SCALE
    // accessors (each optional, all of one count), placed by T * R * S and then the node.
    void addGpuInstances(int index, const glm::mat4& world, const json& ext, const std::string& where) {
        if (!ext.is_object() || !ext.contains("attributes") || !ext["attributes"].is_object())
            fail(where, "expected { \"attributes\": { TRANSLATION, ROTATION, SCALE } }");
        const json& attributes = ext["attributes"];
        const int mesh = model.nodes[size_t(index)].mesh;
        struct Channel {
            const char* name;
            int components;
            std::vector<float> values;
        };
        Channel channels[3] = {{"TRANSLATION", 3, {}}, {"ROTATION", 4, {}}, {"SCALE", 3, {}}};
        size_t count = 0;
        bool any = false;
        for (Channel& c : channels) {
            if (!attributes.contains(c.name)) continue;
            const std::string path = where + ".attributes." + c.name;
            if (!attributes[c.name].is_number_integer()) fail(path, "expected an accessor index");
            const int accessor = checkIndex(attributes[c.name].get<int>(), model.accessors.size(), path, "accessor");
            chargeAccessor(accessor, path);
            c.values = readAccessorFloats(model, accessor, c.components, file + ": " + path);
            checkFinite(c.values.data(), c.values.size(), path);
            const size_t n = c.values.size() / size_t(c.components);
            if (any && n != count)
                fail(path, "has " + std::to_string(n) + " elements; the other attributes have " + std::to_string(count));
            count = n;
            any = true;
        }
        for (const auto& [key, value] : attributes.items())
            if (key != "TRANSLATION" && key != "ROTATION" && key != "SCALE" && key.rfind("_", 0) != 0)
                fail(where + ".attributes." + key,
                     "unknown instance attribute (expected TRANSLATION, ROTATION, SCALE or _CUSTOM)");
        if (!any || count == 0) fail(where + ".attributes", "no TRANSLATION, ROTATION or SCALE elements: nothing to draw");
        charge(uint64_t(count) * sizeof(MeshInstance), where);
        const int batch = int(scene.instances.size());
        for (size_t i = 0; i < count; ++i) {
            glm::dvec3 t(0), s(1);
            glm::dquat r(1, 0, 0, 0);
            const auto& T = channels[0].values;
            const auto& R = channels[1].values;
            const auto& S = channels[2].values;
            if (!T.empty()) t = {T[i * 3], T[i * 3 + 1], T[i * 3 + 2]};
            if (!R.empty()) {
                r = glm::dquat(R[i * 4 + 3], R[i * 4], R[i * 4 + 1], R[i * 4 + 2]);
                const double length = glm::length(r);
                if (!(length > 1e-6))
                    fail(where + ".attributes.ROTATION", "element " + std::to_string(i) + " is not a rotation (zero quaternion)");
                r /= length; // quantized rotations are close to, not exactly, unit length
            }
            if (!S.empty()) s = {S[i * 3], S[i * 3 + 1], S[i * 3 + 2]};
            const glm::dmat4 m = glm::translate(glm::dmat4(1.0), t) * glm::mat4_cast(r) * glm::scale(glm::dmat4(1.0), s);
            MeshInstance instance{mesh, index, glm::mat4(glm::dmat4(world) * m)};
            instance.batch = batch;
            instance.nodeWorld = world;
            instance.local = glm::mat4(m);
            checkFinite(glm::value_ptr(instance.world), 16, where + " instance " + std::to_string(i) + " world matrix");
            scene.instances.push_back(instance);
        }
    }

    // "The camera" is the lowest-index node with a camera (docs/scene-format.md), whatever
    // the traversal order; likewise "the first light".
    std::vector<std::pair<int, Camera>> cameras;
    std::vector<std::pair<int, Light>> lights;

    // glTF 2.0, 3.5.3: the nodes form disjoint strict trees. Checked over every node, reached
    // or not: children exist, nobody has two parents, and no parent chain loops.
    std::vector<int> checkNodeGraph() const {
        const size_t count = model.nodes.size();
        std::vector<int> parent(count, -1);
        for (size_t i = 0; i < count; ++i) {
            const auto& children = model.nodes[i].children;
            for (size_t k = 0; k < children.size(); ++k) {
                const std::string where = "nodes[" + std::to_string(i) + "].children[" + std::to_string(k) + "]";
                const int c = checkIndex(children[k], count, where, "node");
                if (size_t(c) == i) fail(where, "nodes[" + std::to_string(i) + "] is its own child (cycle in the node graph)");
                if (parent[c] >= 0)
                    fail("nodes[" + std::to_string(c) + "]", "has two parents, nodes[" + std::to_string(parent[c]) +
                                                                 "] and nodes[" + std::to_string(i) +
                                                                 "] (glTF nodes form disjoint trees)");
                parent[c] = int(i);
            }
        }
        // With one parent each, a cycle is a parent chain that comes back: walk each chain
        // once (0 unseen, 1 on the current chain, 2 known to end at a root).
        std::vector<char> state(count, 0);
        for (size_t start = 0; start < count; ++start) {
            std::vector<int> chain;
            int n = int(start);
            while (n >= 0 && state[n] == 0) {
                state[n] = 1;
                chain.push_back(n);
                n = parent[n];
            }
            if (n >= 0 && state[n] == 1)
                fail("nodes[" + std::to_string(n) + "]", "is its own ancestor (cycle in the node graph)");
            for (int c : chain) state[c] = 2;
        }
        return parent;
    }

    void loadNodes() {
        const std::vector<int> parent = checkNodeGraph();
        std::vector<int> roots;
        std::string rootsPath = "nodes";
        if (!model.scenes.empty()) {
            const int sceneIndex = model.defaultScene >= 0 ? model.defaultScene : 0;
            checkIndex(sceneIndex, model.scenes.size(), "scene", "scene");
            roots = model.scenes[sceneIndex].nodes;
            rootsPath = "scenes[" + std::to_string(sceneIndex) + "].nodes";
        } else { // no scene: every node that is nobody's child
            for (size_t i = 0; i < model.nodes.size(); ++i)
                if (parent[i] < 0) roots.push_back(int(i));
        }
        // Depth-first, with an explicit stack: a chain of a million nodes must not overflow
        // the call stack.
        std::vector<char> visited(model.nodes.size(), 0);
        for (size_t r = 0; r < roots.size(); ++r) {
            const std::string where = rootsPath + "[" + std::to_string(r) + "]";
            const int root = checkIndex(roots[r], model.nodes.size(), where, "node");
            if (parent[root] >= 0)
                fail(where, "nodes[" + std::to_string(root) + "] is a child of nodes[" + std::to_string(parent[root]) +
                                "], not a root (glTF nodes form disjoint trees)");
            if (visited[root]) fail(where, "nodes[" + std::to_string(root) + "] is listed twice");
            std::vector<std::pair<int, glm::mat4>> stack{{root, glm::mat4(1)}};
            while (!stack.empty()) {
                auto [index, parentWorld] = stack.back();
                stack.pop_back();
                visited[index] = 1;
                const std::string nodePath = "nodes[" + std::to_string(index) + "]";
                const glm::mat4 world = parentWorld * localMatrix(model.nodes[index], nodePath);
                // Finite factors can still overflow in their product.
                checkFinite(glm::value_ptr(world), 16, nodePath + " world matrix (its ancestors' product)");
                visitNode(index, world);
                const auto& children = model.nodes[index].children;
                for (auto c = children.rbegin(); c != children.rend(); ++c) stack.push_back({*c, world});
            }
        }
        auto byNode = [](const auto& a, const auto& b) { return a.first < b.first; };
        std::stable_sort(cameras.begin(), cameras.end(), byNode);
        std::stable_sort(lights.begin(), lights.end(), byNode);
        for (auto& c : cameras) scene.cameras.push_back(std::move(c.second));
        for (auto& l : lights) scene.lights.push_back(std::move(l.second));
    }

    Camera camera(const tinygltf::Camera& c, const glm::mat4& world, const std::string& where) const {
        Camera out;
        out.name = c.name;
        out.world = world;
        if (c.type == "perspective") {
            out.type = Camera::Type::Perspective;
            out.yfov = narrow(c.perspective.yfov);
            out.aspectRatio = narrow(c.perspective.aspectRatio);
            out.znear = narrow(c.perspective.znear);
            out.zfar = narrow(c.perspective.zfar);
            if (!(out.yfov > 0 && out.yfov < 3.14159f)) fail(where + ".perspective.yfov", "expected 0 < yfov < pi");
            if (!(out.znear > 0)) fail(where + ".perspective.znear", "expected znear > 0");
            if (out.zfar != 0 && !(out.zfar > out.znear)) fail(where + ".perspective.zfar", "expected zfar > znear");
        } else if (c.type == "orthographic") {
            out.type = Camera::Type::Orthographic;
            out.xmag = narrow(c.orthographic.xmag);
            out.ymag = narrow(c.orthographic.ymag);
            out.znear = narrow(c.orthographic.znear);
            out.zfar = narrow(c.orthographic.zfar);
            if (out.xmag == 0 || out.ymag == 0) fail(where + ".orthographic", "xmag and ymag must not be zero");
            if (!(out.zfar > out.znear) || out.znear < 0) fail(where + ".orthographic", "expected 0 <= znear < zfar");
        } else {
            fail(where + ".type", "expected perspective or orthographic, got \"" + c.type + "\"");
        }
        const float values[] = {out.yfov, out.aspectRatio, out.znear, out.zfar, out.xmag, out.ymag};
        checkFinite(values, 6, where);
        if (std::fabs(glm::determinant(glm::mat3(world))) < 1e-12f) fail(where, "the camera node's matrix is not invertible");
        return out;
    }

    Light light(const tinygltf::Light& l, const glm::mat4& world, const std::string& where) const {
        Light out;
        if (l.type == "directional")
            out.type = Light::Type::Directional;
        else if (l.type == "point")
            out.type = Light::Type::Point;
        else if (l.type == "spot")
            out.type = Light::Type::Spot;
        else
            fail(where + ".type", "expected directional, point or spot, got \"" + l.type + "\"");
        for (int c = 0; c < 3 && c < int(l.color.size()); ++c) out.color[c] = narrow(l.color[c]);
        out.intensity = narrow(l.intensity);
        out.range = narrow(l.range);
        out.innerConeAngle = narrow(l.spot.innerConeAngle);
        out.outerConeAngle = narrow(l.spot.outerConeAngle);
        if (out.type == Light::Type::Spot && out.outerConeAngle <= 0) out.outerConeAngle = 0.7853982f;
        out.position = glm::vec3(world[3]);
        const glm::vec3 d = glm::mat3(world) * glm::vec3(0, 0, -1);
        out.direction = glm::length(d) > 0 ? glm::normalize(d) : glm::vec3(0, 0, -1);
        checkFinite(&out.color[0], 3, where + ".color");
        const float values[] = {out.range, out.innerConeAngle, out.outerConeAngle};
        checkFinite(values, 3, where);
        if (!std::isfinite(out.intensity) || out.intensity < 0) fail(where + ".intensity", "expected a finite number >= 0");
        return out;
    }

    void computeBounds() {
        scene.boundsMin = glm::vec3(INFINITY);
        scene.boundsMax = glm::vec3(-INFINITY);
        for (const auto& inst : scene.instances)
            for (const auto& prim : scene.meshes[inst.mesh].primitives)
                for (int c = 0; c < 8; ++c) {
                    const glm::vec3 corner((c & 1) ? prim.boundsMax.x : prim.boundsMin.x,
                                           (c & 2) ? prim.boundsMax.y : prim.boundsMin.y,
                                           (c & 4) ? prim.boundsMax.z : prim.boundsMin.z);
                    const glm::vec3 w = glm::vec3(inst.world * glm::vec4(corner, 1));
                    scene.boundsMin = glm::min(scene.boundsMin, w);
                    scene.boundsMax = glm::max(scene.boundsMax, w);
                }
        if (scene.boundsMin.x > scene.boundsMax.x) scene.boundsMin = scene.boundsMax = glm::vec3(0);
    }

    void loadEnvironment() {
        json ext = extensionsOf(model.extensions_json_string, "");
        for (const auto& used : model.extensionsUsed)
            if (used.rfind("OBSCURA_", 0) == 0) scene.usesObscuraExtensions = true;
        if (!ext.contains("OBSCURA_environment")) return;
        scene.usesObscuraExtensions = true;
        try {
            scene.environment = parseEnvironment(ext["OBSCURA_environment"], "extensions.OBSCURA_environment");
        } catch (const InputError& e) {
            throw InputError(file + ": " + e.what());
        }
        const auto& env = *scene.environment;
        const std::string where = "extensions.OBSCURA_environment.source";
        if (env.sourceKind == EnvironmentSourceKind::Equirect)
            checkIndex(env.equirectImage, model.images.size(), where + ".equirect.image", "image");
        if (env.sourceKind == EnvironmentSourceKind::CubeFaces)
            for (int f = 0; f < 6; ++f) checkIndex(env.cubeFaces[f], model.images.size(), where + ".cubeFaces", "image");
        if (env.sourceKind == EnvironmentSourceKind::SceneNode)
            checkIndex(env.sceneNode, model.nodes.size(), where + ".scene.node", "node");
    }
};

} // namespace

Scene loadScene(const fs::path& file, const LoadOptions& options) {
    std::error_code ec;
    const std::string name = file.string();
    if (!fs::exists(file, ec)) throw InputError(name + ": no such file");
    if (!fs::is_regular_file(file, ec)) throw InputError(name + ": not a regular file");
    const uint64_t size = fs::file_size(file, ec);
    if (ec) throw InputError(name + ": cannot read: " + ec.message());
    if (size > (uint64_t(1) << 31)) throw InputError(name + ": larger than 2 GiB");
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(name + ": cannot open for reading");
    std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw InputError(name + ": cannot read");
    Scene scene = loadSceneFromMemory(bytes, name, fs::absolute(file).parent_path(), options);
    scene.source = file;
    return scene;
}

Scene loadSceneFromMemory(const std::vector<unsigned char>& bytes, const std::string& name, const fs::path& folder,
                          const LoadOptions& options) {
    if (bytes.empty()) throw InputError(name + ": the file is empty");
    if (bytes.size() > (size_t(1) << 31)) throw InputError(name + ": larger than 2 GiB");
    std::error_code ec;
    InputGuard guard;
    guard.name = name;
    guard.folder = fs::weakly_canonical(fs::absolute(folder), ec);
    guard.allowed.push_back(guard.folder);
    for (const auto& f : options.allowedFolders) guard.allowed.push_back(fs::weakly_canonical(fs::absolute(f), ec));
    guard.maxFileBytes = std::min<uint64_t>(options.memoryBudget, uint64_t(1) << 31);

    const bool glbName = fs::path(name).extension() == ".glb";
    const bool binary = glbName || (bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0);
    json doc = guard.checkDocument(guard.jsonText(bytes, binary));
    // Compressed geometry: the JSON tinygltf sees is rewritten where it would refuse it.
    const CompressedParts compressed = prepareCompressed(doc, name);
    // Every data URI decoded here, in any image format decodeImage knows by its magic.
    const DataUriPayloads payloads = takeDataUris(doc, name);
    const bool rewrite = !compressed.empty() || !payloads.empty();
    const std::string text = rewrite ? doc.dump(-1, ' ', false, json::error_handler_t::replace) : std::string();
    const std::vector<unsigned char> rewritten = rewrite ? replaceJson(bytes, binary, text) : std::vector<unsigned char>();
    const std::vector<unsigned char>& input = rewrite ? rewritten : bytes;

    ImageLimits limits{options.maxImageDimension, options.maxImagePixels, options.memoryBudget,
                       imagesOfIgnoredTextureExtensions(doc)};
    tinygltf::TinyGLTF gltf;
    gltf.SetStoreOriginalJSONForExtrasAndExtensions(true);
    FileAccess access{guard, payloads};
    gltf.SetFsCallbacks({&fileExists, &expandNothing, &readConfined, &writeNothing, &access});
    gltf.SetImageLoader(&decodeImage, &limits);

    tinygltf::Model model;
    std::string err, warn;
    const std::string baseDir = guard.folder.string();
    bool ok;
    try {
        ok = binary ? gltf.LoadBinaryFromMemory(&model, &err, &warn, input.data(), unsigned(input.size()), baseDir)
                    : gltf.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(input.data()),
                                               unsigned(input.size()), baseDir);
    } catch (const std::exception& e) {
        throw InputError(name + ": " + e.what());
    }
    if (!ok) {
        std::string message = err.empty() ? warn : err;
        while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
        throw InputError(name + ": " + (message.empty() ? std::string("not a valid glTF file") : message));
    }
    if (!warn.empty()) logMessage(LogLevel::Info, name + ": " + warn);
    if (model.asset.version.rfind("2.", 0) != 0)
        throw InputError(name + ": asset.version is \"" + model.asset.version + "\", expected 2.x");
    decodeCompressed(model, compressed, limits.budget, name);
    if (!model.skins.empty()) warnOnce(name + "skins", name + ": skins are ignored (rendered in bind pose)");

    Scene scene;
    scene.source = name;
    Loader loader{model, name, scene, limits.budget, limits.undecoded};
    loader.loadTexturesAndImages();
    loader.loadMaterials();
    loader.loadMeshes();
    loader.loadNodes();
    loader.loadEnvironment();
    loader.computeBounds();
    return scene;
}

} // namespace obscura::scene
