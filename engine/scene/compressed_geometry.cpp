#include "scene/compressed_geometry.h"

#include "scene/accessor_reader.h"

#include <cstring>
#include <limits>
#include <memory>
#include <new>

#include <draco/compression/decode.h>
#include <meshoptimizer.h>
#include <tiny_gltf.h>

#include "util/error.h"

namespace obscura::scene {
using nlohmann::json;

namespace {

[[noreturn]] void fail(const std::string& name, const std::string& where, const std::string& what) {
    throw InputError(name + ": " + where + ": " + what);
}

uint64_t unsignedField(const json& object, const char* key, const std::string& name, const std::string& where, bool required,
                       uint64_t fallback = 0) {
    if (!object.contains(key)) {
        if (required) fail(name, where, "missing \"" + std::string(key) + "\"");
        return fallback;
    }
    const json& v = object[key];
    if (!v.is_number_integer() || v.get<int64_t>() < 0)
        fail(name, where + "." + key, "expected a non-negative integer, got " + v.dump());
    return v.get<uint64_t>();
}

std::string stringField(const json& object, const char* key, const std::string& name, const std::string& where,
                        const char* fallback) {
    if (!object.contains(key)) {
        if (!fallback) fail(name, where, "missing \"" + std::string(key) + "\"");
        return fallback;
    }
    if (!object[key].is_string()) fail(name, where + "." + key, "expected a string, got " + object[key].dump());
    return object[key].get<std::string>();
}

const json* extensionOf(const json& object, const char* extension) {
    if (!object.is_object() || !object.contains("extensions") || !object["extensions"].is_object()) return nullptr;
    const json& e = object["extensions"];
    return e.contains(extension) ? &e[extension] : nullptr;
}

void charge(uint64_t& budget, uint64_t bytes, const std::string& name, const std::string& where) {
    if (bytes > budget)
        fail(name, where,
             "decodes to " + std::to_string(bytes >> 20) + " MiB, beyond the memory budget left (" +
                 std::to_string(budget >> 20) + " MiB; --memory-budget)");
    budget -= bytes;
}

// The checked parameters of one meshopt-compressed view: meshoptimizer asserts on bad strides
// and counts rather than returning an error, so every precondition is checked here first.
MeshoptView meshoptView(const json& doc, size_t index, const json& ext, const std::string& name) {
    const std::string where = "bufferViews[" + std::to_string(index) + "].extensions.EXT_meshopt_compression";
    if (!ext.is_object()) fail(name, where, "expected an object");
    MeshoptView v;
    v.view = int(index);
    v.buffer = int(unsignedField(ext, "buffer", name, where, true));
    v.byteOffset = unsignedField(ext, "byteOffset", name, where, false);
    v.byteLength = unsignedField(ext, "byteLength", name, where, true);
    v.byteStride = unsignedField(ext, "byteStride", name, where, true);
    v.count = unsignedField(ext, "count", name, where, true);
    v.mode = stringField(ext, "mode", name, where, nullptr);
    v.filter = stringField(ext, "filter", name, where, "NONE");
    const size_t buffers = doc.contains("buffers") && doc["buffers"].is_array() ? doc["buffers"].size() : 0;
    if (size_t(v.buffer) >= buffers)
        fail(name, where + ".buffer",
             "buffer " + std::to_string(v.buffer) + " does not exist (there are " + std::to_string(buffers) + ")");
    if (v.count > (uint64_t(1) << 28)) fail(name, where + ".count", std::to_string(v.count) + " exceeds the supported 2^28");
    const std::string stride = std::to_string(v.byteStride);
    if (v.mode == "ATTRIBUTES") {
        if (v.byteStride == 0 || v.byteStride > 256 || v.byteStride % 4)
            fail(name, where + ".byteStride", stride + ": ATTRIBUTES needs a multiple of 4 from 4 to 256");
    } else if (v.mode == "TRIANGLES" || v.mode == "INDICES") {
        if (v.byteStride != 2 && v.byteStride != 4) fail(name, where + ".byteStride", stride + ": " + v.mode + " needs 2 or 4");
        if (v.mode == "TRIANGLES" && v.count % 3)
            fail(name, where + ".count", std::to_string(v.count) + ": TRIANGLES needs a multiple of 3");
        if (v.filter != "NONE") fail(name, where + ".filter", "\"" + v.filter + "\": filters apply to ATTRIBUTES only");
    } else {
        fail(name, where + ".mode", "\"" + v.mode + "\", expected ATTRIBUTES, TRIANGLES or INDICES");
    }
    if (v.filter == "OCTAHEDRAL") {
        if (v.byteStride != 4 && v.byteStride != 8) fail(name, where + ".byteStride", stride + ": OCTAHEDRAL needs 4 or 8");
    } else if (v.filter == "QUATERNION") {
        if (v.byteStride != 8) fail(name, where + ".byteStride", stride + ": QUATERNION needs 8");
    } else if (v.filter != "NONE" && v.filter != "EXPONENTIAL") {
        fail(name, where + ".filter", "\"" + v.filter + "\", expected NONE, OCTAHEDRAL, QUATERNION or EXPONENTIAL");
    }
    return v;
}

DracoPrimitive dracoPrimitive(const json& primitive, const json& ext, int m, int p, const std::string& name) {
    const std::string where =
        "meshes[" + std::to_string(m) + "].primitives[" + std::to_string(p) + "].extensions.KHR_draco_mesh_compression";
    if (!ext.is_object()) fail(name, where, "expected an object");
    DracoPrimitive d;
    d.mesh = m;
    d.primitive = p;
    d.bufferView = int(unsignedField(ext, "bufferView", name, where, true));
    if (!ext.contains("attributes") || !ext["attributes"].is_object())
        fail(name, where + ".attributes", "expected an object of attribute name -> Draco attribute id");
    const json* attributes =
        primitive.contains("attributes") && primitive["attributes"].is_object() ? &primitive["attributes"] : nullptr;
    for (const auto& [attribute, id] : ext["attributes"].items()) {
        if (!id.is_number_integer() || id.get<int64_t>() < 0 || id.get<int64_t>() > std::numeric_limits<int32_t>::max())
            fail(name, where + ".attributes." + attribute, "expected a Draco attribute id (a non-negative integer)");
        if (!attributes || !attributes->contains(attribute))
            fail(name, where + ".attributes." + attribute, "the primitive has no " + attribute + " attribute to decode into");
        d.attributes.push_back({attribute, id.get<int>()});
    }
    const int mode = primitive.contains("mode") && primitive["mode"].is_number_integer() ? primitive["mode"].get<int>() : 4;
    if (mode != 4)
        fail(name, where,
             "Draco streams hold triangles; the primitive's mode is " + std::to_string(mode) + ", not 4 (TRIANGLES)");
    if (primitive.contains("indices")) {
        if (!primitive["indices"].is_number_integer() || primitive["indices"].get<int64_t>() < 0)
            fail(name, where, "the primitive's indices is not an accessor index");
        d.indices = primitive["indices"].get<int>();
    }
    return d;
}

// A new buffer and tightly packed view holding `bytes`; returns the view's index.
int appendView(tinygltf::Model& model, std::vector<unsigned char>&& bytes) {
    tinygltf::Buffer buffer;
    buffer.data = std::move(bytes);
    tinygltf::BufferView view;
    view.buffer = int(model.buffers.size());
    view.byteLength = buffer.data.size();
    model.buffers.push_back(std::move(buffer));
    model.bufferViews.push_back(view);
    return int(model.bufferViews.size()) - 1;
}

template <typename T>
bool convertAll(const draco::PointAttribute& attribute, uint32_t points, int components, unsigned char* out) {
    for (uint32_t i = 0; i < points; ++i) {
        const draco::AttributeValueIndex value = attribute.mapped_index(draco::PointIndex(i));
        if (value.value() >= attribute.size()) return false;
        T element[4];
        if (!attribute.ConvertValue<T>(value, int8_t(components), element)) return false;
        std::memcpy(out + size_t(i) * components * sizeof(T), element, components * sizeof(T));
    }
    return true;
}

bool convertAttribute(const draco::PointAttribute& attribute, int componentType, uint32_t points, int components,
                      unsigned char* out) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return convertAll<float>(attribute, points, components, out);
    case TINYGLTF_COMPONENT_TYPE_BYTE: return convertAll<int8_t>(attribute, points, components, out);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return convertAll<uint8_t>(attribute, points, components, out);
    case TINYGLTF_COMPONENT_TYPE_SHORT: return convertAll<int16_t>(attribute, points, components, out);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return convertAll<uint16_t>(attribute, points, components, out);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return convertAll<uint32_t>(attribute, points, components, out);
    default: return false;
    }
}

// The bytes of a plain (stored, not compressed) buffer range, bounds-checked.
const unsigned char* storedRange(const tinygltf::Model& model, int buffer, uint64_t offset, uint64_t length,
                                 const std::string& name, const std::string& where) {
    if (buffer < 0 || size_t(buffer) >= model.buffers.size())
        fail(name, where, "buffer " + std::to_string(buffer) + " does not exist");
    const auto& data = model.buffers[size_t(buffer)].data;
    if (offset > data.size() || length > data.size() - offset)
        fail(name, where,
             "bytes " + std::to_string(offset) + ".." + std::to_string(offset + length) + " run past the end of buffers[" +
                 std::to_string(buffer) + "] (" + std::to_string(data.size()) + " bytes)");
    return data.data() + offset;
}

void decodeMeshopt(tinygltf::Model& model, const MeshoptView& v, const std::string& name) {
    const std::string where = "bufferViews[" + std::to_string(v.view) + "].extensions.EXT_meshopt_compression";
    if (size_t(v.view) >= model.bufferViews.size()) fail(name, where, "the bufferView does not exist");
    const auto& view = model.bufferViews[size_t(v.view)];
    const uint64_t decodedBytes = v.count * v.byteStride;
    if (decodedBytes > view.byteLength)
        fail(name, where,
             std::to_string(v.count) + " elements of " + std::to_string(v.byteStride) + " bytes need " +
                 std::to_string(decodedBytes) + " bytes; bufferViews[" + std::to_string(v.view) + "].byteLength is " +
                 std::to_string(view.byteLength));
    const unsigned char* source = storedRange(model, v.buffer, v.byteOffset, v.byteLength, name, where);
    if (view.buffer < 0 || size_t(view.buffer) >= model.buffers.size())
        fail(name, where, "the bufferView's buffer does not exist");
    auto& target = model.buffers[size_t(view.buffer)].data;
    if (view.byteOffset > target.size() || decodedBytes > target.size() - view.byteOffset)
        fail(name, where, "the decoded bytes run past the end of buffers[" + std::to_string(view.buffer) + "]");
    unsigned char* out = target.data() + view.byteOffset;
    if (view.buffer == v.buffer && out < source + v.byteLength && source < out + decodedBytes)
        fail(name, where, "the compressed bytes overlap the bytes they decode to");
    int status = 0;
    if (v.mode == "ATTRIBUTES")
        status = meshopt_decodeVertexBuffer(out, v.count, v.byteStride, source, v.byteLength);
    else if (v.mode == "TRIANGLES")
        status = meshopt_decodeIndexBuffer(out, v.count, v.byteStride, source, v.byteLength);
    else
        status = meshopt_decodeIndexSequence(out, v.count, v.byteStride, source, v.byteLength);
    if (status != 0)
        fail(name, where,
             "the " + v.mode + " stream does not decode (meshoptimizer error " + std::to_string(status) +
                 ": truncated, corrupt or of an unknown version)");
    if (v.filter == "OCTAHEDRAL")
        meshopt_decodeFilterOct(out, v.count, v.byteStride);
    else if (v.filter == "QUATERNION")
        meshopt_decodeFilterQuat(out, v.count, v.byteStride);
    else if (v.filter == "EXPONENTIAL")
        meshopt_decodeFilterExp(out, v.count, v.byteStride);
}

// The accessor a Draco attribute fills, with its shape.
struct DracoTarget {
    std::string attribute;
    int id;
    int accessor;
    int components;
    int bytes;
};

// The compressed stream of `d`: bufferViews[d.bufferView]'s bytes, bounds-checked.
const unsigned char* dracoStream(const tinygltf::Model& model, const DracoPrimitive& d, const std::string& name,
                                 const std::string& where) {
    if (size_t(d.bufferView) >= model.bufferViews.size())
        fail(name, where + ".bufferView",
             "bufferView " + std::to_string(d.bufferView) + " does not exist (there are " +
                 std::to_string(model.bufferViews.size()) + ")");
    const auto& view = model.bufferViews[size_t(d.bufferView)];
    return storedRange(model, view.buffer, view.byteOffset, view.byteLength, name,
                       where + ".bufferView (bufferViews[" + std::to_string(d.bufferView) + "])");
}

// The accessors the stream fills, and their sizes (and the indices') charged before anything is
// decoded.
std::vector<DracoTarget> dracoTargets(const tinygltf::Model& model, const tinygltf::Primitive& primitive, const DracoPrimitive& d,
                                      uint64_t& budget, const std::string& name, const std::string& primPath) {
    std::vector<DracoTarget> targets;
    for (const auto& [attribute, id] : d.attributes) {
        const int accessor = primitive.attributes.at(attribute);
        if (accessor < 0 || size_t(accessor) >= model.accessors.size())
            fail(name, primPath + ".attributes." + attribute, "accessor " + std::to_string(accessor) + " does not exist");
        const auto& a = model.accessors[size_t(accessor)];
        const bool scalarOrVector = a.type == TINYGLTF_TYPE_SCALAR || a.type == TINYGLTF_TYPE_VEC2 ||
                                    a.type == TINYGLTF_TYPE_VEC3 || a.type == TINYGLTF_TYPE_VEC4;
        const int components = scalarOrVector ? typeComponents(a.type) : 0, bytes = componentSize(a.componentType);
        if (!components || !bytes)
            fail(name, primPath + ".attributes." + attribute,
                 "a Draco attribute must be SCALAR or VECn of a known componentType");
        if (a.count > (size_t(1) << 28))
            fail(name, primPath + ".attributes." + attribute, "count " + std::to_string(a.count) + " exceeds the supported 2^28");
        charge(budget, uint64_t(a.count) * components * bytes, name, primPath + ".attributes." + attribute);
        targets.push_back({attribute, id, accessor, components, bytes});
    }
    if (d.indices >= 0) {
        if (size_t(d.indices) >= model.accessors.size())
            fail(name, primPath + ".indices", "accessor " + std::to_string(d.indices) + " does not exist");
        const auto& a = model.accessors[size_t(d.indices)];
        if (a.count > (size_t(1) << 28))
            fail(name, primPath + ".indices", "count " + std::to_string(a.count) + " exceeds the supported 2^28");
        charge(budget, uint64_t(a.count) * 4, name, primPath + ".indices");
    }
    return targets;
}

std::unique_ptr<draco::Mesh> decodeDracoMesh(const unsigned char* stream, size_t length, const std::string& name,
                                             const std::string& where) {
    std::unique_ptr<draco::Mesh> mesh;
    try {
        draco::DecoderBuffer buffer;
        buffer.Init(reinterpret_cast<const char*>(stream), length);
        draco::Decoder decoder;
        auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
        if (!decoded.ok()) fail(name, where, "the Draco stream does not decode (" + decoded.status().error_msg_string() + ")");
        mesh = std::move(decoded).value();
    } catch (const std::bad_alloc&) {
        fail(name, where, "the Draco stream asks for more memory than is available");
    }
    if (!mesh) fail(name, where, "the Draco stream does not decode to a mesh");
    return mesh;
}

// Target `t`'s accessor pointed at a new view of the decoded attribute's values.
void fillDracoAttribute(tinygltf::Model& model, const draco::Mesh& mesh, const DracoTarget& t, const std::string& name,
                        const std::string& where) {
    const uint32_t points = mesh.num_points();
    auto& accessor = model.accessors[size_t(t.accessor)];
    const std::string at = where + ".attributes." + t.attribute;
    const draco::PointAttribute* attribute = mesh.GetAttributeByUniqueId(uint32_t(t.id));
    if (!attribute) fail(name, at, "the Draco stream has no attribute with id " + std::to_string(t.id));
    if (accessor.count != points)
        fail(name, at,
             "the Draco stream decodes " + std::to_string(points) + " vertices; accessors[" + std::to_string(t.accessor) +
                 "].count is " + std::to_string(accessor.count));
    if (attribute->num_components() != t.components)
        fail(name, at,
             "the Draco attribute has " + std::to_string(int(attribute->num_components())) + " components; accessors[" +
                 std::to_string(t.accessor) + "] has " + std::to_string(t.components));
    if (accessor.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT &&
        (attribute->data_type() == draco::DT_FLOAT32 || attribute->data_type() == draco::DT_FLOAT64))
        fail(name, at, "the Draco attribute holds floats; accessors[" + std::to_string(t.accessor) + "] declares integers");
    std::vector<unsigned char> bytes(size_t(points) * t.components * t.bytes);
    if (!convertAttribute(*attribute, accessor.componentType, points, t.components, bytes.data()))
        fail(name, at, "the Draco attribute's values do not convert to accessors[" + std::to_string(t.accessor) + "]'s type");
    accessor.bufferView = appendView(model, std::move(bytes));
    accessor.byteOffset = 0;
    accessor.sparse.isSparse = false;
}

// The faces as a triangle list in the primitive's indices accessor (made when it has none); each
// index is checked against the vertex count by the loader, as for stored indices.
void fillDracoIndices(tinygltf::Model& model, tinygltf::Primitive& primitive, const draco::Mesh& mesh, int indices,
                      uint64_t& budget, const std::string& name, const std::string& primPath, const std::string& where) {
    const uint64_t indexCount = uint64_t(mesh.num_faces()) * 3;
    if (indices < 0) {
        charge(budget, indexCount * 4, name, primPath + ".indices");
        tinygltf::Accessor a;
        a.type = TINYGLTF_TYPE_SCALAR;
        a.count = size_t(indexCount);
        model.accessors.push_back(a);
        indices = int(model.accessors.size()) - 1;
    }
    auto& accessor = model.accessors[size_t(indices)];
    if (accessor.count != indexCount)
        fail(name, where,
             "the Draco stream decodes " + std::to_string(mesh.num_faces()) + " triangles (" + std::to_string(indexCount) +
                 " indices); accessors[" + std::to_string(indices) + "].count is " + std::to_string(accessor.count));
    std::vector<unsigned char> bytes(size_t(indexCount) * 4);
    for (uint32_t f = 0; f < mesh.num_faces(); ++f) {
        const auto& face = mesh.face(draco::FaceIndex(f));
        for (int k = 0; k < 3; ++k) {
            const uint32_t index = face[k].value();
            std::memcpy(bytes.data() + (size_t(f) * 3 + k) * 4, &index, 4);
        }
    }
    accessor.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    accessor.bufferView = appendView(model, std::move(bytes));
    accessor.byteOffset = 0;
    accessor.sparse.isSparse = false;
    primitive.indices = indices;
}

void decodeDraco(tinygltf::Model& model, const DracoPrimitive& d, uint64_t& budget, const std::string& name) {
    const std::string primPath = "meshes[" + std::to_string(d.mesh) + "].primitives[" + std::to_string(d.primitive) + "]";
    const std::string where = primPath + ".extensions.KHR_draco_mesh_compression";
    auto& primitive = model.meshes.at(size_t(d.mesh)).primitives.at(size_t(d.primitive));
    const unsigned char* stream = dracoStream(model, d, name, where);
    const size_t streamBytes = model.bufferViews[size_t(d.bufferView)].byteLength;
    const std::vector<DracoTarget> targets = dracoTargets(model, primitive, d, budget, name, primPath);
    const std::unique_ptr<draco::Mesh> mesh = decodeDracoMesh(stream, streamBytes, name, where);
    for (const DracoTarget& t : targets) fillDracoAttribute(model, *mesh, t, name, where);
    fillDracoIndices(model, primitive, *mesh, d.indices, budget, name, primPath, where);
}

} // namespace

CompressedParts prepareCompressed(json& doc, const std::string& name) {
    CompressedParts parts;
    if (doc.contains("bufferViews") && doc["bufferViews"].is_array()) {
        json& views = doc["bufferViews"];
        for (size_t i = 0; i < views.size(); ++i)
            if (const json* ext = extensionOf(views[i], "EXT_meshopt_compression"))
                parts.meshopt.push_back(meshoptView(doc, i, *ext, name));
    }
    if (doc.contains("buffers") && doc["buffers"].is_array()) {
        json& buffers = doc["buffers"];
        for (size_t i = 0; i < buffers.size(); ++i) {
            const json* ext = extensionOf(buffers[i], "EXT_meshopt_compression");
            if (!ext || !ext->is_object() || !ext->contains("fallback") || (*ext)["fallback"] != true) continue;
            // Decoded data fills it: its stored bytes (if any) are never read. tinygltf would
            // look for them (or, in a .glb, take the BIN chunk), so it sees a 4-byte stub.
            const uint64_t length = unsignedField(buffers[i], "byteLength", name, "buffers[" + std::to_string(i) + "]", true);
            parts.stubBuffers.push_back({int(i), length});
            buffers[i] = json{{"byteLength", 4}, {"uri", "data:application/octet-stream;base64,AAAAAA=="}};
        }
        // A fallback buffer holds only what compressed views decode into.
        for (const auto& [buffer, length] : parts.stubBuffers) {
            if (!doc.contains("bufferViews")) break;
            const json& views = doc["bufferViews"];
            for (size_t i = 0; i < views.size(); ++i)
                if (views[i].is_object() && views[i].contains("buffer") && views[i]["buffer"] == buffer &&
                    !extensionOf(views[i], "EXT_meshopt_compression"))
                    fail(name, "bufferViews[" + std::to_string(i) + "]",
                         "reads buffers[" + std::to_string(buffer) +
                             "], a meshopt fallback buffer whose bytes are not stored, "
                             "without EXT_meshopt_compression");
            for (const auto& m : parts.meshopt)
                if (m.buffer == buffer)
                    fail(name, "bufferViews[" + std::to_string(m.view) + "].extensions.EXT_meshopt_compression.buffer",
                         "buffers[" + std::to_string(buffer) + "] is a fallback buffer; the compressed bytes must be stored");
            // tinygltf decodes images while it parses, before any meshopt view is decoded: an image
            // in the stub would be read past its 4 bytes.
            if (doc.contains("images") && doc["images"].is_array())
                for (size_t i = 0; i < doc["images"].size(); ++i) {
                    const json& image = doc["images"][i];
                    if (!image.is_object() || !image.contains("bufferView") || !image["bufferView"].is_number_unsigned())
                        continue;
                    const size_t view = image["bufferView"].get<size_t>();
                    if (view < views.size() && views[view].is_object() && views[view].contains("buffer") &&
                        views[view]["buffer"] == buffer)
                        fail(name, "images[" + std::to_string(i) + "].bufferView",
                             "bufferViews[" + std::to_string(view) + "] lies in buffers[" + std::to_string(buffer) +
                                 "], a meshopt fallback buffer whose bytes are not stored; an image's bytes must be stored");
                }
        }
    }
    if (doc.contains("meshes") && doc["meshes"].is_array()) {
        json& meshes = doc["meshes"];
        for (size_t m = 0; m < meshes.size(); ++m) {
            if (!meshes[m].is_object() || !meshes[m].contains("primitives") || !meshes[m]["primitives"].is_array()) continue;
            json& primitives = meshes[m]["primitives"];
            for (size_t p = 0; p < primitives.size(); ++p) {
                const json* ext = extensionOf(primitives[p], "KHR_draco_mesh_compression");
                if (!ext) continue;
                parts.draco.push_back(dracoPrimitive(primitives[p], *ext, int(m), int(p), name));
                // tinygltf refuses index accessors without a bufferView (Draco's have none).
                primitives[p].erase("indices");
            }
        }
    }
    return parts;
}

void decodeCompressed(tinygltf::Model& model, const CompressedParts& parts, uint64_t& budget, const std::string& name) {
    for (const auto& [buffer, length] : parts.stubBuffers) {
        const std::string where = "buffers[" + std::to_string(buffer) + "]";
        charge(budget, length, name, where + " (meshopt fallback buffer)");
        model.buffers.at(size_t(buffer)).data.assign(size_t(length), 0);
    }
    for (const auto& v : parts.meshopt) decodeMeshopt(model, v, name);
    for (const auto& d : parts.draco) decodeDraco(model, d, budget, name);
}

std::vector<unsigned char> replaceJson(const std::vector<unsigned char>& bytes, bool binary, const std::string& text) {
    if (!binary) return std::vector<unsigned char>(text.begin(), text.end());
    // The container was checked by InputGuard::jsonText: header, JSON chunk, optional BIN chunk.
    auto u32 = [&](size_t at) {
        return uint32_t(bytes[at]) | uint32_t(bytes[at + 1]) << 8 | uint32_t(bytes[at + 2]) << 16 | uint32_t(bytes[at + 3]) << 24;
    };
    const size_t binAt = (20 + size_t(u32(12)) + 3) & ~size_t(3);
    std::string padded = text;
    while (padded.size() % 4) padded += ' ';
    std::vector<unsigned char> out;
    auto put = [&](uint32_t v) {
        for (int i = 0; i < 4; ++i) out.push_back(uint8_t(v >> (8 * i)));
    };
    const size_t rest = binAt < bytes.size() ? bytes.size() - binAt : 0;
    out.insert(out.end(), {'g', 'l', 'T', 'F'});
    put(2);
    put(uint32_t(12 + 8 + padded.size() + rest));
    put(uint32_t(padded.size()));
    out.insert(out.end(), {'J', 'S', 'O', 'N'});
    out.insert(out.end(), padded.begin(), padded.end());
    if (rest) out.insert(out.end(), bytes.begin() + long(binAt), bytes.end());
    return out;
}

} // namespace obscura::scene
