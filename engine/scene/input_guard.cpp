#include "scene/input_guard.h"

#include <cstring>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "scene/extension_support.h"
#include "util/error.h"

namespace obscura::scene {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

uint32_t readU32(const unsigned char* p) {
    return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

std::string fourcc(const unsigned char* p) {
    std::string s;
    for (int i = 0; i < 4; ++i) {
        const unsigned char c = p[i];
        if (c >= 32 && c < 127)
            s += char(c);
        else {
            static const char* hex = "0123456789abcdef";
            s += "\\x";
            s += hex[c >> 4];
            s += hex[c & 15];
        }
    }
    return s;
}

// Depth of [ and { nesting, outside strings; the text need not be valid JSON.
int nestingDepth(const std::string& text, int limit) {
    int depth = 0, deepest = 0;
    bool inString = false;
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (inString) {
            if (c == '\\')
                ++i;
            else if (c == '"')
                inString = false;
        } else if (c == '"') {
            inString = true;
        } else if (c == '[' || c == '{') {
            deepest = std::max(deepest, ++depth);
            if (deepest > limit) return deepest;
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
    return deepest;
}

bool startsWith(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

// "data:MEDIATYPE[;base64],..." -> MEDIATYPE; "" if the URI has no comma.
std::string dataUriMediaType(const std::string& uri, bool* base64) {
    const size_t comma = uri.find(',');
    if (comma == std::string::npos) return "";
    std::string head = uri.substr(5, comma - 5);
    *base64 = head.size() >= 7 && head.compare(head.size() - 7, 7, ";base64") == 0;
    const size_t semi = head.find(';');
    return semi == std::string::npos ? head : head.substr(0, semi);
}

} // namespace

bool isInsideFolder(const fs::path& file, const fs::path& folder) {
    auto f = file.begin(), d = folder.begin();
    for (; d != folder.end(); ++d, ++f) {
        if (d->empty()) continue;
        if (f == file.end() || *f != *d) return false;
    }
    return true;
}

std::string percentDecode(const std::string& uri) {
    auto hexValue = [](char c) -> int {
        if (c >= '0' && c <= '9') return c - '0';
        if (c >= 'a' && c <= 'f') return c - 'a' + 10;
        if (c >= 'A' && c <= 'F') return c - 'A' + 10;
        return -1;
    };
    std::string out;
    for (size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size() && hexValue(uri[i + 1]) >= 0 && hexValue(uri[i + 2]) >= 0) {
            out += char(hexValue(uri[i + 1]) * 16 + hexValue(uri[i + 2]));
            i += 2;
        } else {
            out += uri[i];
        }
    }
    return out;
}

const char* imageFormatOf(const unsigned char* b, size_t n) {
    if (n >= 8 && std::memcmp(b, "\x89PNG\r\n\x1a\n", 8) == 0) return "PNG";
    if (n >= 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF) return "JPEG";
    if ((n >= 11 && std::memcmp(b, "#?RADIANCE\n", 11) == 0) || (n >= 7 && std::memcmp(b, "#?RGBE\n", 7) == 0))
        return "Radiance HDR";
    return nullptr;
}

bool pngDeclaredSize(const unsigned char* b, size_t n, uint32_t* width, uint32_t* height) {
    // signature (8), IHDR length (4), "IHDR" (4), width (4, big-endian), height (4)
    if (n < 24 || std::memcmp(b, "\x89PNG\r\n\x1a\n", 8) != 0 || std::memcmp(b + 12, "IHDR", 4) != 0) return false;
    auto be32 = [](const unsigned char* p) { return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | p[3]; };
    *width = be32(b + 16);
    *height = be32(b + 20);
    return true;
}

std::string InputGuard::jsonText(const std::vector<unsigned char>& bytes, bool binary) const {
    if (!binary) return std::string(bytes.begin(), bytes.end());
    // glTF 2.0, 4.4: 12-byte header (magic, version, length), then chunks of
    // (length, type, data); the first is JSON, an optional second is BIN.
    const size_t size = bytes.size();
    if (size < 12) throw InputError(name + ": truncated .glb: " + std::to_string(size) + " bytes, the header alone needs 12");
    const unsigned char* p = bytes.data();
    if (std::memcmp(p, "glTF", 4) != 0)
        throw InputError(name + ": not a .glb file: the magic is '" + fourcc(p) + "', expected 'glTF'");
    const uint32_t version = readU32(p + 4), length = readU32(p + 8);
    if (version != 2) throw InputError(name + ": .glb container version " + std::to_string(version) + ", expected 2");
    if (length > size)
        throw InputError(name + ": truncated .glb: the header's length is " + std::to_string(length) + " bytes, the file has " +
                         std::to_string(size));
    if (length < size)
        throw InputError(name + ": .glb header's length " + std::to_string(length) + " differs from the file size " +
                         std::to_string(size));
    if (length < 20) throw InputError(name + ": truncated .glb: no room for the JSON chunk header at byte 12");
    const uint32_t jsonLength = readU32(p + 12);
    if (std::memcmp(p + 16, "JSON", 4) != 0)
        throw InputError(name + ": .glb chunk 0 has type '" + fourcc(p + 16) + "', expected 'JSON'");
    if (jsonLength == 0 || jsonLength > length - 20)
        throw InputError(name + ": .glb chunk 0 (JSON) declares " + std::to_string(jsonLength) + " bytes; " +
                         std::to_string(length - 20) + " follow its header");
    size_t next = 20 + size_t(jsonLength);
    next = (next + 3) & ~size_t(3);
    if (next < length) {
        if (length - next < 8)
            throw InputError(name + ": .glb has " + std::to_string(length - next) + " stray bytes after the JSON chunk at byte " +
                             std::to_string(next));
        const uint32_t binLength = readU32(p + next);
        if (binLength > length - next - 8)
            throw InputError(name + ": .glb chunk 1 ('" + fourcc(p + next + 4) + "') declares " + std::to_string(binLength) +
                             " bytes; " + std::to_string(length - next - 8) + " follow its header");
        if (std::memcmp(p + next + 4, "BIN\0", 4) != 0)
            throw InputError(name + ": .glb chunk 1 has type '" + fourcc(p + next + 4) + "', expected 'BIN\\x00'");
    }
    return std::string(reinterpret_cast<const char*>(p + 20), jsonLength);
}

fs::path InputGuard::resolveUri(const std::string& uri, const std::string& where) const {
    const std::string decoded = percentDecode(uri);
    if (decoded.find('\0') != std::string::npos) throw InputError(name + ": " + where + ": the URI contains a NUL byte");
    const size_t colon = decoded.find(':'), slash = decoded.find('/');
    if (colon != std::string::npos && colon > 1 && (slash == std::string::npos || colon < slash))
        throw InputError(name + ": " + where + ": \"" + uri +
                         "\" has a URI scheme; only relative paths and data: URIs are supported");
    const fs::path given(decoded);
    std::error_code ec;
    fs::path real = fs::weakly_canonical(given.is_absolute() ? given : folder / given, ec);
    if (ec) throw InputError(name + ": " + where + ": cannot resolve \"" + uri + "\": " + ec.message());
    bool inside = false;
    for (const auto& a : allowed) inside = inside || isInsideFolder(real, a);
    if (!inside)
        throw InputError(name + ": " + where + ": \"" + uri + "\" " +
                         (given.is_absolute() ? std::string("is an absolute path") : "resolves to " + real.string()) +
                         " outside the scene's folder " + folder.string() + " (pass --allow-outside FOLDER to permit it)");
    if (!fs::exists(real, ec)) throw InputError(name + ": " + where + ": \"" + uri + "\": no such file (" + real.string() + ")");
    if (!fs::is_regular_file(real, ec)) throw InputError(name + ": " + where + ": \"" + uri + "\" is not a regular file");
    const uint64_t bytes = fs::file_size(real, ec);
    if (ec) throw InputError(name + ": " + where + ": cannot read \"" + uri + "\": " + ec.message());
    if (bytes > maxFileBytes)
        throw InputError(name + ": " + where + ": \"" + uri + "\" has " + std::to_string(bytes) +
                         " bytes, more than the limit of " + std::to_string(maxFileBytes));
    if (access(real.c_str(), R_OK) != 0) throw InputError(name + ": " + where + ": \"" + uri + "\" is not readable");
    return real;
}

namespace {

// Buffer views against their buffers' declared lengths (tinygltf makes buffers exactly that
// long). tinygltf hands an image's buffer view to the decoder without this check.
void checkBufferViews(const json& doc, const std::string& name) {
    auto nonNegative = [&](const json& v, const std::string& where) -> uint64_t {
        if (!v.is_number_integer() || v.get<int64_t>() < 0)
            throw InputError(name + ": " + where + ": expected a non-negative integer, got " + v.dump());
        return v.get<uint64_t>();
    };
    std::vector<uint64_t> bufferLengths;
    if (doc.contains("buffers"))
        for (size_t i = 0; i < doc["buffers"].size(); ++i) {
            const json& b = doc["buffers"][i];
            const std::string where = "buffers[" + std::to_string(i) + "].byteLength";
            if (!b.contains("byteLength")) throw InputError(name + ": " + where + ": missing");
            bufferLengths.push_back(nonNegative(b["byteLength"], where));
        }
    if (doc.contains("bufferViews")) {
        const json& views = doc["bufferViews"];
        if (!views.is_array()) throw InputError(name + ": bufferViews: expected an array");
        for (size_t i = 0; i < views.size(); ++i) {
            const std::string where = "bufferViews[" + std::to_string(i) + "]";
            const json& v = views[i];
            if (!v.is_object() || !v.contains("buffer") || !v.contains("byteLength"))
                throw InputError(name + ": " + where + ": expected an object with \"buffer\" and \"byteLength\"");
            const uint64_t buffer = nonNegative(v["buffer"], where + ".buffer");
            if (buffer >= bufferLengths.size())
                throw InputError(name + ": " + where + ".buffer: buffer " + std::to_string(buffer) +
                                 " does not exist (there are " + std::to_string(bufferLengths.size()) + ")");
            const uint64_t offset = v.contains("byteOffset") ? nonNegative(v["byteOffset"], where + ".byteOffset") : 0;
            const uint64_t length = nonNegative(v["byteLength"], where + ".byteLength");
            if (length == 0) throw InputError(name + ": " + where + ".byteLength: must be at least 1");
            if (offset > bufferLengths[buffer] || length > bufferLengths[buffer] - offset)
                throw InputError(name + ": " + where + " (offset " + std::to_string(offset) + ", length " +
                                 std::to_string(length) + ") runs past the end of buffers[" + std::to_string(buffer) + "] (" +
                                 std::to_string(bufferLengths[buffer]) + " bytes)");
        }
    }
}

} // namespace

json InputGuard::checkDocument(const std::string& text) const {
    const int depth = nestingDepth(text, maxJsonDepth);
    if (depth > maxJsonDepth) throw InputError(name + ": JSON nested deeper than " + std::to_string(maxJsonDepth) + " levels");
    json doc;
    try {
        doc = json::parse(text);
    } catch (const json::exception& e) {
        throw InputError(name + ": malformed JSON: " + e.what());
    }
    if (!doc.is_object()) throw InputError(name + ": the JSON is not an object (expected a glTF document)");
    checkExtensions(doc, name); // before anything else: a refused extension is the reason to give
    if (!doc.contains("asset") || !doc["asset"].is_object() || !doc["asset"].contains("version"))
        throw InputError(name + ": asset.version: missing (required by glTF 2.0)");

    auto checkList = [&](const char* key, bool isImage) {
        if (!doc.contains(key)) return;
        const json& list = doc[key];
        if (!list.is_array()) throw InputError(name + ": " + key + ": expected an array");
        for (size_t i = 0; i < list.size(); ++i) {
            const std::string where = std::string(key) + "[" + std::to_string(i) + "]";
            const json& item = list[i];
            if (!item.is_object()) throw InputError(name + ": " + where + ": expected an object");
            if (isImage && item.contains("mimeType")) {
                const json& m = item["mimeType"];
                if (!m.is_string() || !allowedImageMediaType(doc, m.get<std::string>()))
                    throw InputError(name + ": " + where + ".mimeType: " + m.dump() +
                                     ", glTF allows \"image/png\" and \"image/jpeg\"" +
                                     " (and \"image/webp\" with EXT_texture_webp in extensionsUsed)");
            }
            if (!item.contains("uri")) continue;
            if (!item["uri"].is_string()) throw InputError(name + ": " + where + ".uri: expected a string");
            const std::string& uri = item["uri"].get_ref<const std::string&>();
            if (startsWith(uri, "data:")) {
                bool base64 = false;
                const std::string media = dataUriMediaType(uri, &base64);
                const bool ok = isImage ? allowedImageMediaType(doc, media)
                                        : (media == "application/octet-stream" || media == "application/gltf-buffer");
                if (!ok)
                    throw InputError(
                        name + ": " + where + ".uri: a data URI of media type \"" + media + "\"; glTF allows " +
                        (isImage ? "image/png and image/jpeg" : "application/octet-stream and application/gltf-buffer"));
                if (!base64) throw InputError(name + ": " + where + ".uri: data URIs must be base64-encoded");
            } else {
                resolveUri(uri, where + ".uri");
            }
        }
    };
    checkList("buffers", false);
    checkList("images", true);

    checkBufferViews(doc, name);
    return doc;
}

} // namespace obscura::scene
