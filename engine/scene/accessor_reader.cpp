#include "scene/accessor_reader.h"

#include <cstring>
#include <limits>

#include <tiny_gltf.h>

#include "util/error.h"

namespace obscura::scene {
namespace {

[[noreturn]] void fail(const std::string& what, const std::string& message) { throw InputError(what + ": " + message); }

double readComponent(const uint8_t* p, int componentType, bool normalized) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
        int8_t v;
        std::memcpy(&v, p, 1);
        return normalized ? std::max(double(v) / 127.0, -1.0) : double(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? double(*p) / 255.0 : double(*p);
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
        int16_t v;
        std::memcpy(&v, p, 2);
        return normalized ? std::max(double(v) / 32767.0, -1.0) : double(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        uint16_t v;
        std::memcpy(&v, p, 2);
        return normalized ? double(v) / 65535.0 : double(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
        uint32_t v;
        std::memcpy(&v, p, 4);
        return normalized ? double(v) / 4294967295.0 : double(v);
    }
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
        float v;
        std::memcpy(&v, p, 4);
        return double(v);
    }
    }
    return 0.0;
}

// A checked view of `count` elements of `elementBytes` each, `stride` apart, in a buffer view.
struct ElementRange {
    const uint8_t* base = nullptr;
    uint64_t stride = 0;
};

ElementRange checkedRange(const tinygltf::Model& model, int bufferViewIndex, uint64_t byteOffset, uint64_t count,
                          uint64_t elementBytes, uint64_t declaredStride, const std::string& what) {
    if (bufferViewIndex < 0 || size_t(bufferViewIndex) >= model.bufferViews.size())
        fail(what, "bufferView " + std::to_string(bufferViewIndex) + " does not exist (there are " +
                       std::to_string(model.bufferViews.size()) + ")");
    const auto& view = model.bufferViews[bufferViewIndex];
    const std::string viewName = "bufferViews[" + std::to_string(bufferViewIndex) + "]";
    if (view.buffer < 0 || size_t(view.buffer) >= model.buffers.size())
        fail(what, viewName + ".buffer " + std::to_string(view.buffer) + " does not exist");
    const auto& buffer = model.buffers[view.buffer];
    const uint64_t viewOffset = view.byteOffset, viewLength = view.byteLength;
    if (viewOffset > buffer.data.size() || viewLength > buffer.data.size() - viewOffset)
        fail(what, viewName + " (offset " + std::to_string(viewOffset) + ", length " + std::to_string(viewLength) +
                       ") runs past the end of buffers[" + std::to_string(view.buffer) + "] (" +
                       std::to_string(buffer.data.size()) + " bytes)");
    const uint64_t stride = declaredStride ? declaredStride : elementBytes;
    if (declaredStride && (declaredStride < elementBytes || declaredStride > 252))
        fail(what, viewName + ".byteStride " + std::to_string(declaredStride) + " is smaller than an element (" +
                       std::to_string(elementBytes) + " bytes) or above 252");
    if (count == 0) return {buffer.data.data() + viewOffset, stride};
    // byteOffset + stride * (count - 1) + elementBytes <= viewLength, without overflow.
    const uint64_t maxCount = std::numeric_limits<uint32_t>::max();
    if (count > maxCount) fail(what, "count " + std::to_string(count) + " is too large");
    const uint64_t end = byteOffset + stride * (count - 1) + elementBytes;
    if (byteOffset > viewLength || end > viewLength)
        fail(what, "needs bytes " + std::to_string(byteOffset) + ".." + std::to_string(end) + " of " + viewName + ", which has " +
                       std::to_string(viewLength));
    return {buffer.data.data() + viewOffset + byteOffset, stride};
}

const tinygltf::Accessor& accessorAt(const tinygltf::Model& model, int index, const std::string& what) {
    if (index < 0 || size_t(index) >= model.accessors.size())
        fail(what,
             "accessor " + std::to_string(index) + " does not exist (there are " + std::to_string(model.accessors.size()) + ")");
    return model.accessors[index];
}

} // namespace

int typeComponents(int type) {
    switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    case TINYGLTF_TYPE_MAT2: return 4;
    case TINYGLTF_TYPE_MAT3: return 9;
    case TINYGLTF_TYPE_MAT4: return 16;
    default: return 0;
    }
}

int componentSize(int componentType) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
    }
}

int accessorComponents(const tinygltf::Model& model, int index, const std::string& what) {
    const auto& a = accessorAt(model, index, what);
    const int n = typeComponents(a.type);
    if (!n) fail(what, "accessors[" + std::to_string(index) + "] has an unknown type");
    return n;
}

std::vector<float> readAccessorFloats(const tinygltf::Model& model, int index, int components, const std::string& what) {
    const auto& a = accessorAt(model, index, what);
    const std::string name = what + " (accessors[" + std::to_string(index) + "])";
    const int n = typeComponents(a.type);
    const int size = componentSize(a.componentType);
    if (!n || !size) fail(name, "unknown type or componentType " + std::to_string(a.componentType));
    if (n != components) fail(name, "has " + std::to_string(n) + " components, expected " + std::to_string(components));
    const uint64_t count = a.count;
    if (count > (uint64_t(1) << 28)) fail(name, "count " + std::to_string(count) + " exceeds the supported 2^28");
    std::vector<float> out(size_t(count) * n, 0.0f);
    if (a.bufferView >= 0) {
        const uint64_t declaredStride =
            model.bufferViews.size() > size_t(a.bufferView) ? model.bufferViews[a.bufferView].byteStride : 0;
        ElementRange r = checkedRange(model, a.bufferView, a.byteOffset, count, uint64_t(size) * n, declaredStride, name);
        for (uint64_t i = 0; i < count; ++i)
            for (int c = 0; c < n; ++c)
                out[i * n + c] = float(readComponent(r.base + i * r.stride + uint64_t(c) * size, a.componentType, a.normalized));
    }
    if (a.sparse.isSparse) {
        const auto& s = a.sparse;
        if (s.count <= 0 || uint64_t(s.count) > count)
            fail(name, "sparse.count " + std::to_string(s.count) + " is not in 1.." + std::to_string(count));
        const int indexSize = componentSize(s.indices.componentType);
        if (indexSize == 0 || s.indices.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ||
            s.indices.componentType == TINYGLTF_COMPONENT_TYPE_BYTE || s.indices.componentType == TINYGLTF_COMPONENT_TYPE_SHORT)
            fail(name, "sparse.indices.componentType must be an unsigned integer type");
        ElementRange ri = checkedRange(model, s.indices.bufferView, uint64_t(std::max(0, s.indices.byteOffset)),
                                       uint64_t(s.count), indexSize, 0, name + " sparse.indices");
        ElementRange rv = checkedRange(model, s.values.bufferView, uint64_t(std::max(0, s.values.byteOffset)), uint64_t(s.count),
                                       uint64_t(size) * n, 0, name + " sparse.values");
        for (int i = 0; i < s.count; ++i) {
            const uint64_t target = uint64_t(readComponent(ri.base + uint64_t(i) * indexSize, s.indices.componentType, false));
            if (target >= count)
                fail(name, "sparse index " + std::to_string(target) + " is past the accessor's count " + std::to_string(count));
            for (int c = 0; c < n; ++c)
                out[target * n + c] =
                    float(readComponent(rv.base + uint64_t(i) * rv.stride + uint64_t(c) * size, a.componentType, a.normalized));
        }
    }
    return out;
}

std::vector<uint32_t> readAccessorIndices(const tinygltf::Model& model, int index, const std::string& what) {
    const auto& a = accessorAt(model, index, what);
    const std::string name = what + " (accessors[" + std::to_string(index) + "])";
    if (a.type != TINYGLTF_TYPE_SCALAR) fail(name, "indices must be SCALAR");
    if (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        fail(name, "indices must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT, got componentType " +
                       std::to_string(a.componentType));
    std::vector<float> unused;
    // Read as integers directly (floats would lose precision past 2^24).
    const uint64_t count = a.count;
    if (count > (uint64_t(1) << 28)) fail(name, "count " + std::to_string(count) + " exceeds the supported 2^28");
    std::vector<uint32_t> out(count, 0);
    const int size = componentSize(a.componentType);
    if (a.bufferView >= 0) {
        const uint64_t declaredStride =
            model.bufferViews.size() > size_t(a.bufferView) ? model.bufferViews[a.bufferView].byteStride : 0;
        ElementRange r = checkedRange(model, a.bufferView, a.byteOffset, count, size, declaredStride, name);
        for (uint64_t i = 0; i < count; ++i) out[i] = uint32_t(readComponent(r.base + i * r.stride, a.componentType, false));
    }
    if (a.sparse.isSparse) {
        const auto& s = a.sparse;
        if (s.count <= 0 || uint64_t(s.count) > count) fail(name, "sparse.count is out of range");
        const int indexSize = componentSize(s.indices.componentType);
        if (indexSize == 0 || s.indices.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT)
            fail(name, "sparse.indices.componentType must be an unsigned integer type");
        ElementRange ri = checkedRange(model, s.indices.bufferView, uint64_t(std::max(0, s.indices.byteOffset)),
                                       uint64_t(s.count), indexSize, 0, name + " sparse.indices");
        ElementRange rv = checkedRange(model, s.values.bufferView, uint64_t(std::max(0, s.values.byteOffset)), uint64_t(s.count),
                                       size, 0, name + " sparse.values");
        for (int i = 0; i < s.count; ++i) {
            const uint64_t target = uint64_t(readComponent(ri.base + uint64_t(i) * indexSize, s.indices.componentType, false));
            if (target >= count) fail(name, "sparse index past the accessor's count");
            out[target] = uint32_t(readComponent(rv.base + uint64_t(i) * size, a.componentType, false));
        }
    }
    return out;
}

} // namespace obscura::scene
