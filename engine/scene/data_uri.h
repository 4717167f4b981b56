#pragma once
// Base64 data URIs of buffers[] and images[], decoded once before tinygltf parses the document.
//
// tinygltf 2.7 decodes a data URI one character at a time (a search of the alphabet per
// character, a push_back per byte) after copying the URI string several times, and parses the
// megabytes of base64 text as JSON a second time: about half of loading the showcase. Here
// each payload is decoded with a table in one pass, and the document tinygltf parses names it
// by a stand-in URI (`obscura-data:buffers/0`) that the loader's file callbacks serve from
// memory. A stand-in has a URI scheme, which InputGuard::checkDocument refuses in a file's own
// URIs, so no real file can be mistaken for one.
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace obscura::scene {

struct DataUriPayloads {
    std::map<std::string, std::vector<unsigned char>> byStandIn; // stand-in URI -> decoded bytes
    bool empty() const { return byStandIn.empty(); }
    // The bytes of a stand-in URI, or nullptr if `uri` is not one.
    const std::vector<unsigned char>* find(const std::string& uri) const;
};

// Decodes every base64 data URI in doc's buffers[].uri and images[].uri and replaces it by its
// stand-in. The document must have passed InputGuard::checkDocument (media types checked).
// Throws InputError naming `file`, the JSON path and the fault: a character outside the
// base64 alphabet (with its position), a bad length or padding, or a buffer whose decoded
// size differs from its byteLength.
DataUriPayloads takeDataUris(nlohmann::json& doc, const std::string& file);

// RFC 4648 section 4 base64 (alphabet A-Z a-z 0-9 + /), '=' padding optional at the end only.
// Throws InputError "`where`: ..." on anything else.
std::vector<unsigned char> decodeBase64(std::string_view text, const std::string& where);

} // namespace obscura::scene
