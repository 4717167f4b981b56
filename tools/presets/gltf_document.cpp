#include "gltf_document.h"

#include <cctype>
#include <cstring>
#include <fstream>
#include <iterator>

#include "util/atomic_file.h"
#include "util/error.h"
#include "util/formatted.h"

namespace obscura::presets {
namespace {

using uchar = unsigned char;
constexpr uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr uint32_t kJsonChunk = 0x4E4F534A; // "JSON"
constexpr uint32_t kBinChunk = 0x004E4942;  // "BIN\0"

uint32_t readU32(const std::vector<uint8_t>& bytes, size_t at) {
    uint32_t v = 0;
    std::memcpy(&v, bytes.data() + at, 4);
    return v;
}

void appendU32(std::vector<uint8_t>& out, uint32_t v) {
    const auto* p = reinterpret_cast<const uint8_t*>(&v);
    out.insert(out.end(), p, p + 4);
}

Json parseJson(const uint8_t* begin, const uint8_t* end, const std::string& name) {
    try {
        Json json = Json::parse(begin, end);
        if (!json.is_object()) throw InputError(name + ": the glTF JSON is not an object");
        return json;
    } catch (const Json::parse_error& e) {
        throw InputError(name + ": not valid JSON: " + e.what());
    }
}

// RFC 4648 base64, for data URIs.
std::string base64(const std::vector<uint8_t>& bytes) {
    static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (size_t i = 0; i < bytes.size(); i += 3) {
        const uint32_t b0 = bytes[i], b1 = i + 1 < bytes.size() ? bytes[i + 1] : 0, b2 = i + 2 < bytes.size() ? bytes[i + 2] : 0;
        const uint32_t triple = (b0 << 16) | (b1 << 8) | b2;
        out += kAlphabet[(triple >> 18) & 63];
        out += kAlphabet[(triple >> 12) & 63];
        out += i + 1 < bytes.size() ? kAlphabet[(triple >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? kAlphabet[triple & 63] : '=';
    }
    return out;
}

// By the file's magic: PNG, JPEG, WebP (KHR_texture_webp); empty for anything else.
std::string imageMimeType(const std::vector<uint8_t>& encoded) {
    static const uint8_t kPng[] = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
    if (encoded.size() >= 8 && std::memcmp(encoded.data(), kPng, 8) == 0) return "image/png";
    if (encoded.size() >= 3 && encoded[0] == 0xFF && encoded[1] == 0xD8 && encoded[2] == 0xFF) return "image/jpeg";
    if (encoded.size() >= 12 && std::memcmp(encoded.data(), "RIFF", 4) == 0 && std::memcmp(encoded.data() + 8, "WEBP", 4) == 0)
        return "image/webp";
    return "";
}

std::string mimeTypeOf(const std::vector<uint8_t>& encoded, const std::string& name) {
    const std::string mime = imageMimeType(encoded);
    if (mime != "image/png" && mime != "image/jpeg") throw InputError(name + ": not a PNG or JPEG image (glTF's image formats)");
    return mime;
}

// URIs in glTF are percent-encoded (RFC 3986); a relative one names a file beside the scene.
std::string percentDecoded(const std::string& uri) {
    std::string out;
    for (size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(uchar(uri[i + 1])) && std::isxdigit(uchar(uri[i + 2]))) {
            out += char(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            out += uri[i];
        }
    }
    return out;
}

std::string percentEncoded(const std::string& path) {
    std::string out;
    for (const char c : path) {
        const bool plain = std::isalnum(uchar(c)) || std::strchr("-._~/!$&'()*+,;=:@", c);
        out += plain ? std::string(1, c) : formatted("%%%02X", unsigned(uchar(c)));
    }
    return out;
}

} // namespace

Json& arrayMember(Json& object, const std::string& key) {
    if (!object.contains(key)) object[key] = Json::array();
    return object[key];
}

GltfDocument parseGltfDocument(const std::vector<uint8_t>& bytes, const std::string& name, const std::filesystem::path& folder) {
    GltfDocument doc;
    doc.name = name;
    doc.folder = folder;
    if (bytes.size() >= 4 && readU32(bytes, 0) == kGlbMagic) {
        doc.glb = true;
        if (bytes.size() < 20) throw InputError(name + ": GLB shorter than its header and first chunk header");
        if (readU32(bytes, 4) != 2)
            throw InputError(name + ": GLB version " + std::to_string(readU32(bytes, 4)) + ", expected 2");
        const size_t total = std::min<size_t>(readU32(bytes, 8), bytes.size());
        size_t at = 12;
        bool sawJson = false;
        while (at + 8 <= total) {
            const uint32_t length = readU32(bytes, at), type = readU32(bytes, at + 4);
            if (at + 8 + size_t(length) > total)
                throw InputError(name + ": GLB chunk at byte " + std::to_string(at) + " runs past the end of the file");
            const uint8_t* data = bytes.data() + at + 8;
            if (type == kJsonChunk && !sawJson) {
                doc.json = parseJson(data, data + length, name);
                sawJson = true;
            } else if (type == kBinChunk && sawJson && doc.binaryChunk.empty()) {
                doc.binaryChunk.assign(data, data + length);
            }
            at += 8 + size_t(length);
        }
        if (!sawJson) throw InputError(name + ": GLB without a JSON chunk");
        // The chunk is padded to 4 bytes; buffers[0].byteLength says how much of it is the buffer.
        if (!doc.binaryChunk.empty() && doc.json.contains("buffers") && !doc.json["buffers"].empty() &&
            !doc.json["buffers"][0].contains("uri") && doc.json["buffers"][0].contains("byteLength") &&
            doc.json["buffers"][0]["byteLength"].is_number_unsigned()) {
            const size_t length = doc.json["buffers"][0]["byteLength"].get<size_t>();
            if (length <= doc.binaryChunk.size()) doc.binaryChunk.resize(length);
        }
    } else {
        doc.json = parseJson(bytes.data(), bytes.data() + bytes.size(), name);
    }
    return doc;
}

GltfDocument readGltfDocument(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(file.string() + ": cannot open the file");
    const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return parseGltfDocument(bytes, file.string(), file.parent_path());
}

std::vector<uint8_t> serializeGltfDocument(const GltfDocument& document) {
    const std::string text = document.json.dump(document.glb ? -1 : 2);
    if (!document.glb) return std::vector<uint8_t>(text.begin(), text.end());
    std::vector<uint8_t> jsonChunk(text.begin(), text.end());
    while (jsonChunk.size() % 4) jsonChunk.push_back(' ');
    std::vector<uint8_t> binChunk = document.binaryChunk;
    while (binChunk.size() % 4) binChunk.push_back(0);
    std::vector<uint8_t> out;
    appendU32(out, kGlbMagic);
    appendU32(out, 2);
    appendU32(out, uint32_t(12 + 8 + jsonChunk.size() + (binChunk.empty() ? 0 : 8 + binChunk.size())));
    appendU32(out, uint32_t(jsonChunk.size()));
    appendU32(out, kJsonChunk);
    out.insert(out.end(), jsonChunk.begin(), jsonChunk.end());
    if (!binChunk.empty()) {
        appendU32(out, uint32_t(binChunk.size()));
        appendU32(out, kBinChunk);
        out.insert(out.end(), binChunk.begin(), binChunk.end());
    }
    return out;
}

void writeGltfDocument(const GltfDocument& document, const std::filesystem::path& file) {
    const std::vector<uint8_t> bytes = serializeGltfDocument(document);
    writeTextFile(file, std::string(bytes.begin(), bytes.end()));
}

std::vector<std::string> relocateGltfDocument(GltfDocument& document, const std::filesystem::path& folder) {
    const std::filesystem::path from = std::filesystem::absolute(document.folder), to = std::filesystem::absolute(folder);
    std::vector<std::string> embedded;
    for (const char* array : {"buffers", "images"}) {
        if (!document.json.contains(array) || !document.json[array].is_array()) continue;
        for (Json& item : document.json[array]) {
            if (!item.is_object() || !item.contains("uri") || !item["uri"].is_string()) continue;
            const std::string uri = item["uri"].get<std::string>();
            if (uri.rfind("data:", 0) == 0 || uri.find("://") != std::string::npos) continue;
            const std::filesystem::path decoded = percentDecoded(uri);
            if (decoded.is_absolute()) continue;
            const std::filesystem::path file = (from / decoded).lexically_normal();
            const std::string relative = file.lexically_relative(to).generic_string();
            if (!relative.empty() && relative.rfind("..", 0) != 0) {
                item["uri"] = percentEncoded(relative);
                continue;
            }
            // Outside the new folder, where a renderer that confines URIs to the scene's folder
            // would refuse it: the file's bytes go into the document instead.
            std::ifstream in(file, std::ios::binary);
            if (!in)
                throw InputError(document.name + ": cannot read " + file.string() + " (" + std::string(array) + " uri \"" + uri +
                                 "\")");
            const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
            std::string mime = "application/octet-stream";
            if (std::string(array) == "images") {
                mime = item.contains("mimeType") && item["mimeType"].is_string() ? item["mimeType"].get<std::string>()
                                                                                 : imageMimeType(bytes);
                if (mime.empty())
                    throw InputError(document.name + ": " + file.string() + ": an image of a format glTF has no MIME type for");
            }
            item["uri"] = "data:" + mime + ";base64," + base64(bytes);
            embedded.push_back(file.string());
        }
    }
    document.folder = folder;
    return embedded;
}

int addImage(GltfDocument& document, const std::vector<uint8_t>& encoded, const std::string& name) {
    const std::string mime = mimeTypeOf(encoded, name);
    Json image = Json::object();
    image["name"] = name;
    Json& buffers = arrayMember(document.json, "buffers");
    const bool inBinaryChunk = document.glb && !buffers.empty() && !buffers[0].contains("uri");
    if (inBinaryChunk) {
        while (document.binaryChunk.size() % 4) document.binaryChunk.push_back(0);
        const size_t offset = document.binaryChunk.size();
        document.binaryChunk.insert(document.binaryChunk.end(), encoded.begin(), encoded.end());
        buffers[0]["byteLength"] = document.binaryChunk.size();
        Json view = Json::object();
        view["buffer"] = 0;
        view["byteOffset"] = offset;
        view["byteLength"] = encoded.size();
        Json& views = arrayMember(document.json, "bufferViews");
        views.push_back(view);
        image["bufferView"] = views.size() - 1;
        image["mimeType"] = mime;
    } else {
        if (buffers.empty()) document.json.erase("buffers"); // arrayMember made it; glTF forbids empty arrays
        image["uri"] = "data:" + mime + ";base64," + base64(encoded);
    }
    Json& images = arrayMember(document.json, "images");
    images.push_back(image);
    return int(images.size() - 1);
}

int addTexture(GltfDocument& document, int image, int wrap, int minFilter, int magFilter) {
    Json sampler = Json::object();
    sampler["magFilter"] = magFilter;
    sampler["minFilter"] = minFilter;
    sampler["wrapS"] = wrap;
    sampler["wrapT"] = wrap;
    Json& samplers = arrayMember(document.json, "samplers");
    samplers.push_back(sampler);
    Json texture = Json::object();
    texture["sampler"] = samplers.size() - 1;
    texture["source"] = image;
    Json& textures = arrayMember(document.json, "textures");
    textures.push_back(texture);
    return int(textures.size() - 1);
}

void useExtension(GltfDocument& document, const std::string& extension) {
    Json& used = arrayMember(document.json, "extensionsUsed");
    for (const auto& e : used)
        if (e == extension) return;
    used.push_back(extension);
}

} // namespace obscura::presets
