#include "scene/gltf_loader.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <set>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>
#include <stb_image.h>
#include <tiny_gltf.h>

#include "scene/accessor_reader.h"
#include "scene/geometry.h"
#include "util/error.h"
#include "util/log.h"

namespace obscura::scene {
namespace fs = std::filesystem;
using nlohmann::json;

const std::vector<std::string>& supportedExtensions() {
    static const std::vector<std::string> list = {
        "KHR_lights_punctual", "KHR_materials_unlit",   "KHR_texture_transform",   "KHR_mesh_quantization",
        "OBSCURA_texgen",      "OBSCURA_bump",          "OBSCURA_texture_shading", "OBSCURA_environment"};
    return list;
}

const Material& materialOf(const Scene& scene, int index) {
    static const Material defaultMaterial;
    return index >= 0 && size_t(index) < scene.materials.size() ? scene.materials[index] : defaultMaterial;
}

namespace {

struct FileAccess {
    std::vector<fs::path> allowed; // canonical folders
    std::string lastError;
};

bool isInside(const fs::path& file, const fs::path& folder) {
    auto f = file.begin(), d = folder.begin();
    for (; d != folder.end(); ++d, ++f) {
        if (d->empty()) continue;
        if (f == file.end() || *f != *d) return false;
    }
    return true;
}

// URIs may only reach files inside the scene's folder (or --allow-outside folders); symlinks
// are resolved first, so a link out of the folder is refused too. No shell expansion.
bool readConfined(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
    auto* access = static_cast<FileAccess*>(user);
    std::error_code ec;
    const fs::path real = fs::weakly_canonical(fs::path(path), ec);
    if (ec) {
        *err = "cannot resolve '" + path + "': " + ec.message();
        access->lastError = *err;
        return false;
    }
    const bool ok = std::any_of(access->allowed.begin(), access->allowed.end(),
                                [&](const fs::path& folder) { return isInside(real, folder); });
    if (!ok) {
        *err = "'" + path + "' is outside the scene's folder (pass --allow-outside FOLDER to permit it)";
        access->lastError = *err;
        return false;
    }
    std::ifstream in(real, std::ios::binary);
    if (!in) {
        *err = "cannot read '" + path + "'";
        access->lastError = *err;
        return false;
    }
    out->assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return true;
}

bool fileExists(const std::string& path, void*) {
    std::error_code ec;
    return fs::is_regular_file(path, ec);
}
std::string expandNothing(const std::string& path, void*) { return path; }
bool writeNothing(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    *err = "writing is not supported";
    return false;
}

struct ImageLimits {
    uint32_t maxDimension;
    uint64_t maxPixels;
};

// Decodes PNG/JPEG to RGBA8 and Radiance .hdr to RGBA32F, after checking the declared size.
bool decodeImage(tinygltf::Image* image, const int index, std::string* err, std::string*, int, int,
                 const unsigned char* bytes, int size, void* user) {
    const auto* limits = static_cast<const ImageLimits*>(user);
    const std::string name = "images[" + std::to_string(index) + "]";
    int w = 0, h = 0, comp = 0;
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
    if (stbi_is_hdr_from_memory(bytes, size)) {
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

    int checkIndex(int index, size_t size, const std::string& where, const char* what) const {
        if (index < 0 || size_t(index) >= size)
            fail(where, std::string(what) + " " + std::to_string(index) + " does not exist (there are " +
                            std::to_string(size) + ")");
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
    TextureRef textureRef(const tinygltf::NormalTextureInfo& info, const std::string& where) const {
        tinygltf::TextureInfo t;
        t.index = info.index;
        t.texCoord = info.texCoord;
        t.extensions_json_string = info.extensions_json_string;
        return textureRef(t, where);
    }

    // KHR_texture_transform: uv' = T * R * S * uv (the extension's matrix order).
    glm::mat3 textureTransform(const json& t, const std::string& where) const {
        glm::vec2 offset(0), scale(1);
        float rotation = 0;
        auto num = [&](const json& v, const std::string& w) {
            if (!v.is_number() || !std::isfinite(v.get<double>())) fail(w, "expected a finite number");
            return v.get<float>();
        };
        if (t.contains("offset")) offset = {num(t["offset"].at(0), where), num(t["offset"].at(1), where)};
        if (t.contains("scale")) scale = {num(t["scale"].at(0), where), num(t["scale"].at(1), where)};
        if (t.contains("rotation")) rotation = num(t["rotation"], where);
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
            for (int c = 0; c < 4 && c < int(pbr.baseColorFactor.size()); ++c) out.baseColorFactor[c] = float(pbr.baseColorFactor[c]);
            checkFinite(&out.baseColorFactor[0], 4, where + ".pbrMetallicRoughness.baseColorFactor");
            out.baseColorTexture = textureRef(pbr.baseColorTexture, where + ".pbrMetallicRoughness.baseColorTexture");
            out.metallic = float(std::clamp(pbr.metallicFactor, 0.0, 1.0));
            out.roughness = float(std::clamp(pbr.roughnessFactor, 0.0, 1.0));
            for (int c = 0; c < 3 && c < int(m.emissiveFactor.size()); ++c) out.emissiveFactor[c] = float(m.emissiveFactor[c]);
            out.normalTexture = textureRef(m.normalTexture, where + ".normalTexture");
            out.normalScale = float(m.normalTexture.scale);
            if (m.alphaMode == "MASK") out.alphaMode = AlphaMode::Mask;
            else if (m.alphaMode == "BLEND") out.alphaMode = AlphaMode::Blend;
            else if (m.alphaMode == "OPAQUE" || m.alphaMode.empty()) out.alphaMode = AlphaMode::Opaque;
            else fail(where + ".alphaMode", "expected OPAQUE, MASK or BLEND, got \"" + m.alphaMode + "\"");
            out.alphaCutoff = float(m.alphaCutoff);
            out.doubleSided = m.doubleSided;

            json ext = extensionsOf(m.extensions_json_string, where);
            const std::string epath = where + ".extensions.";
            try {
                out.unlit = ext.contains("KHR_materials_unlit");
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
                    checkIndex(out.texgen->source.cubeSampler, model.samplers.size(), epath + "OBSCURA_texgen.cubeTexture.sampler", "sampler");
            }
            if (out.bump) checkIndex(out.bump->heightTexture, model.textures.size(), epath + "OBSCURA_bump.heightTexture.index", "texture");
            if (out.texgen && out.textureShading)
                fail(epath + "OBSCURA_texture_shading", "cannot be combined with OBSCURA_texgen on one material (both generate texture coordinates for the one effect texture unit)");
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
            if (s.magFilter != -1 && s.magFilter != 9728 && s.magFilter != 9729) fail(where + ".magFilter", "unknown filter " + std::to_string(s.magFilter));
            if (s.minFilter != -1 && (s.minFilter < 9728 || s.minFilter > 9987 || (s.minFilter > 9729 && s.minFilter < 9984)))
                fail(where + ".minFilter", "unknown filter " + std::to_string(s.minFilter));
            scene.samplers.push_back(out);
        }
        for (size_t i = 0; i < model.textures.size(); ++i) {
            const auto& t = model.textures[i];
            const std::string where = "textures[" + std::to_string(i) + "]";
            Texture out;
            if (t.source < 0) fail(where, "has no source image (extensions providing one are not supported)");
            out.image = checkIndex(t.source, model.images.size(), where + ".source", "image");
            if (t.sampler >= 0) out.sampler = checkIndex(t.sampler, model.samplers.size(), where + ".sampler", "sampler");
            scene.textures.push_back(out);
        }
        for (size_t i = 0; i < model.images.size(); ++i) {
            const auto& img = model.images[i];
            const std::string where = "images[" + std::to_string(i) + "]";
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

    Primitive loadPrimitive(const tinygltf::Primitive& p, const std::string& where) {
        Primitive out;
        if (p.material >= 0) out.material = checkIndex(p.material, model.materials.size(), where + ".material", "material");
        auto attribute = [&](const char* name) -> int {
            auto it = p.attributes.find(name);
            return it == p.attributes.end() ? -1 : it->second;
        };
        const int position = attribute("POSITION");
        if (position < 0) fail(where, "has no POSITION attribute");
        const std::string apath = where + ".attributes.";
        std::vector<float> pos = readAccessorFloats(model, position, 3, file + ": " + apath + "POSITION");
        checkFinite(pos.data(), pos.size(), apath + "POSITION");
        const size_t n = pos.size() / 3;
        out.vertices.resize(n);
        for (size_t i = 0; i < n; ++i) out.vertices[i].position = {pos[i * 3], pos[i * 3 + 1], pos[i * 3 + 2]};

        const int normal = attribute("NORMAL");
        if (normal >= 0) {
            auto v = readAccessorFloats(model, normal, 3, file + ": " + apath + "NORMAL");
            if (v.size() != pos.size()) fail(apath + "NORMAL", "count differs from POSITION's");
            checkFinite(v.data(), v.size(), apath + "NORMAL");
            for (size_t i = 0; i < n; ++i) out.vertices[i].normal = {v[i * 3], v[i * 3 + 1], v[i * 3 + 2]};
        }
        const int uv = attribute("TEXCOORD_0");
        if (uv >= 0) {
            auto v = readAccessorFloats(model, uv, 2, file + ": " + apath + "TEXCOORD_0");
            if (v.size() / 2 != n) fail(apath + "TEXCOORD_0", "count differs from POSITION's");
            checkFinite(v.data(), v.size(), apath + "TEXCOORD_0");
            for (size_t i = 0; i < n; ++i) out.vertices[i].uv0 = {v[i * 2], v[i * 2 + 1]};
            out.hasTexcoords = true;
        }
        const int color = attribute("COLOR_0");
        if (color >= 0) {
            const int comps = accessorComponents(model, color, file + ": " + apath + "COLOR_0");
            if (comps != 3 && comps != 4) fail(apath + "COLOR_0", "must be VEC3 or VEC4");
            auto v = readAccessorFloats(model, color, comps, file + ": " + apath + "COLOR_0");
            if (v.size() / comps != n) fail(apath + "COLOR_0", "count differs from POSITION's");
            checkFinite(v.data(), v.size(), apath + "COLOR_0");
            for (size_t i = 0; i < n; ++i)
                out.vertices[i].color = {v[i * comps], v[i * comps + 1], v[i * comps + 2], comps == 4 ? v[i * comps + 3] : 1.0f};
            out.hasVertexColors = true;
        }
        const int tangent = attribute("TANGENT");
        if (tangent >= 0) {
            auto v = readAccessorFloats(model, tangent, 4, file + ": " + apath + "TANGENT");
            if (v.size() / 4 != n) fail(apath + "TANGENT", "count differs from POSITION's");
            checkFinite(v.data(), v.size(), apath + "TANGENT");
            for (size_t i = 0; i < n; ++i) out.vertices[i].tangent = {v[i * 4], v[i * 4 + 1], v[i * 4 + 2], v[i * 4 + 3]};
            out.hasTangents = true;
        }

        std::vector<uint32_t> indices;
        if (p.indices >= 0) {
            indices = readAccessorIndices(model, p.indices, file + ": " + where + ".indices");
            for (uint32_t index : indices)
                if (index >= n) fail(where + ".indices", "index " + std::to_string(index) + " is past the vertex count " + std::to_string(n));
        } else {
            indices.resize(n);
            for (size_t i = 0; i < n; ++i) indices[i] = uint32_t(i);
        }
        out.indices = triangulate(indices, p.mode);

        if (normal < 0) {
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
                    warnOnce(file + where, file + ": " + where + ": points and lines are not rendered (mode " + std::to_string(p.mode) + ")");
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
            if (!node.translation.empty()) t = {node.translation[0], node.translation[1], node.translation[2]};
            if (!node.rotation.empty()) r = glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
            if (!node.scale.empty()) s = {node.scale[0], node.scale[1], node.scale[2]};
            m = glm::translate(glm::dmat4(1.0), t) * glm::mat4_cast(r) * glm::scale(glm::dmat4(1.0), s);
        }
        glm::mat4 f(m);
        checkFinite(glm::value_ptr(f), 16, where + " transform");
        return f;
    }

    void visit(int index, const glm::mat4& parent, std::vector<char>& state, const std::string& where) {
        checkIndex(index, model.nodes.size(), where, "node");
        const std::string nodePath = "nodes[" + std::to_string(index) + "]";
        if (state[index] == 1) fail(nodePath, "is its own ancestor (cycle in the node graph)");
        if (state[index] == 2) fail(nodePath, "has more than one parent (glTF nodes form disjoint trees)");
        state[index] = 1;
        const auto& node = model.nodes[index];
        const glm::mat4 world = parent * localMatrix(node, nodePath);
        if (node.mesh >= 0) {
            checkIndex(node.mesh, model.meshes.size(), nodePath + ".mesh", "mesh");
            scene.instances.push_back({node.mesh, index, world});
        }
        if (node.camera >= 0) {
            checkIndex(node.camera, model.cameras.size(), nodePath + ".camera", "camera");
            scene.cameras.push_back(camera(model.cameras[node.camera], world, "cameras[" + std::to_string(node.camera) + "]"));
        }
        json ext = extensionsOf(node.extensions_json_string, nodePath);
        if (ext.contains("KHR_lights_punctual")) {
            const json& l = ext["KHR_lights_punctual"];
            if (!l.contains("light") || !l["light"].is_number_integer())
                fail(nodePath + ".extensions.KHR_lights_punctual", "expected { \"light\": N }");
            const int li = checkIndex(l["light"].get<int>(), model.lights.size(), nodePath + ".extensions.KHR_lights_punctual.light", "light");
            scene.lights.push_back(light(model.lights[li], world, "extensions.KHR_lights_punctual.lights[" + std::to_string(li) + "]"));
        }
        for (int child : node.children) visit(child, world, state, nodePath + ".children");
        state[index] = 2;
    }

    Camera camera(const tinygltf::Camera& c, const glm::mat4& world, const std::string& where) const {
        Camera out;
        out.name = c.name;
        out.world = world;
        if (c.type == "perspective") {
            out.type = Camera::Type::Perspective;
            out.yfov = float(c.perspective.yfov);
            out.aspectRatio = float(c.perspective.aspectRatio);
            out.znear = float(c.perspective.znear);
            out.zfar = float(c.perspective.zfar);
            if (!(out.yfov > 0 && out.yfov < 3.14159f)) fail(where + ".perspective.yfov", "expected 0 < yfov < pi");
            if (!(out.znear > 0)) fail(where + ".perspective.znear", "expected znear > 0");
            if (out.zfar != 0 && !(out.zfar > out.znear)) fail(where + ".perspective.zfar", "expected zfar > znear");
        } else if (c.type == "orthographic") {
            out.type = Camera::Type::Orthographic;
            out.xmag = float(c.orthographic.xmag);
            out.ymag = float(c.orthographic.ymag);
            out.znear = float(c.orthographic.znear);
            out.zfar = float(c.orthographic.zfar);
            if (out.xmag == 0 || out.ymag == 0) fail(where + ".orthographic", "xmag and ymag must not be zero");
            if (!(out.zfar > out.znear) || out.znear < 0) fail(where + ".orthographic", "expected 0 <= znear < zfar");
        } else {
            fail(where + ".type", "expected perspective or orthographic, got \"" + c.type + "\"");
        }
        if (std::fabs(glm::determinant(glm::mat3(world))) < 1e-12f) fail(where, "the camera node's matrix is not invertible");
        return out;
    }

    Light light(const tinygltf::Light& l, const glm::mat4& world, const std::string& where) const {
        Light out;
        if (l.type == "directional") out.type = Light::Type::Directional;
        else if (l.type == "point") out.type = Light::Type::Point;
        else if (l.type == "spot") out.type = Light::Type::Spot;
        else fail(where + ".type", "expected directional, point or spot, got \"" + l.type + "\"");
        for (int c = 0; c < 3 && c < int(l.color.size()); ++c) out.color[c] = float(l.color[c]);
        out.intensity = float(l.intensity);
        out.range = float(l.range);
        out.innerConeAngle = float(l.spot.innerConeAngle);
        out.outerConeAngle = float(l.spot.outerConeAngle);
        if (out.type == Light::Type::Spot && out.outerConeAngle <= 0) out.outerConeAngle = 0.7853982f;
        out.position = glm::vec3(world[3]);
        const glm::vec3 d = glm::mat3(world) * glm::vec3(0, 0, -1);
        out.direction = glm::length(d) > 0 ? glm::normalize(d) : glm::vec3(0, 0, -1);
        checkFinite(&out.color[0], 3, where + ".color");
        if (!std::isfinite(out.intensity) || out.intensity < 0) fail(where + ".intensity", "expected a finite number >= 0");
        return out;
    }

    void loadNodes() {
        std::vector<int> roots;
        if (!model.scenes.empty()) {
            const int sceneIndex = model.defaultScene >= 0 ? model.defaultScene : 0;
            checkIndex(sceneIndex, model.scenes.size(), "scene", "scene");
            roots = model.scenes[sceneIndex].nodes;
        } else { // no scene: every node that is nobody's child
            std::vector<char> isChild(model.nodes.size(), 0);
            for (const auto& n : model.nodes)
                for (int c : n.children)
                    if (c >= 0 && size_t(c) < isChild.size()) isChild[c] = 1;
            for (size_t i = 0; i < model.nodes.size(); ++i)
                if (!isChild[i]) roots.push_back(int(i));
        }
        std::vector<char> state(model.nodes.size(), 0);
        for (int root : roots) visit(root, glm::mat4(1), state, "scenes.nodes");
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
        if (!ext.contains("OBSCURA_environment")) return;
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
    if (!fs::exists(file, ec)) throw InputError(file.string() + ": no such file");
    if (!fs::is_regular_file(file, ec)) throw InputError(file.string() + ": not a regular file");
    const std::string name = file.string();

    FileAccess access;
    access.allowed.push_back(fs::weakly_canonical(fs::absolute(file), ec).parent_path());
    for (const auto& folder : options.allowedFolders) access.allowed.push_back(fs::weakly_canonical(fs::absolute(folder), ec));
    ImageLimits limits{options.maxImageDimension, options.maxImagePixels};

    tinygltf::TinyGLTF gltf;
    gltf.SetStoreOriginalJSONForExtrasAndExtensions(true);
    gltf.SetFsCallbacks({&fileExists, &expandNothing, &readConfined, &writeNothing, &access});
    gltf.SetImageLoader(&decodeImage, &limits);

    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(name + ": cannot open for reading");
    std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
    if (bytes.empty()) throw InputError(name + ": the file is empty");
    if (bytes.size() > (size_t(1) << 31)) throw InputError(name + ": larger than 2 GiB");

    tinygltf::Model model;
    std::string err, warn;
    const std::string baseDir = fs::absolute(file).parent_path().string();
    bool ok;
    try {
        ok = binary ? gltf.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), unsigned(bytes.size()), baseDir)
                    : gltf.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(bytes.data()),
                                               unsigned(bytes.size()), baseDir);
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
    for (const auto& required : model.extensionsRequired) {
        const auto& known = supportedExtensions();
        if (std::find(known.begin(), known.end(), required) == known.end())
            throw InputError(name + ": extensionsRequired lists \"" + required + "\", which this renderer does not support");
    }
    if (!model.skins.empty()) warnOnce(name + "skins", name + ": skins are ignored (rendered in bind pose)");

    Scene scene;
    scene.source = file;
    Loader loader{model, name, scene};
    loader.loadTexturesAndImages();
    loader.loadMaterials();
    loader.loadMeshes();
    loader.loadNodes();
    loader.loadEnvironment();
    loader.computeBounds();
    return scene;
}

} // namespace obscura::scene
