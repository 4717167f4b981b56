#include "scene/data_uri.h"

#include <array>
#include <cstdio>
#include <cstdint>

#include "util/error.h"

namespace obscura::scene {
namespace {

constexpr std::array<int8_t, 256> kSextetOf = [] {
    std::array<int8_t, 256> t{};
    t.fill(-1);
    const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    for (int i = 0; i < 64; ++i) t[uint8_t(alphabet[i])] = int8_t(i);
    return t;
}();

std::string describe(unsigned char c) {
    if (c >= 0x21 && c < 0x7f) return std::string("'") + char(c) + "'";
    char b[8];
    std::snprintf(b, sizeof b, "0x%02x", c);
    return b;
}

} // namespace

std::vector<unsigned char> decodeBase64(std::string_view text, const std::string& where) {
    size_t n = text.size();
    size_t padding = 0;
    while (n > 0 && padding < 2 && text[n - 1] == '=') --n, ++padding;
    const auto* in = reinterpret_cast<const unsigned char*>(text.data());
    auto notInAlphabet = [&](size_t i) {
        return InputError(where + ": " + describe(in[i]) + " at character " + std::to_string(i) +
                          " of the base64 payload is not in the base64 alphabet");
    };
    auto sextet = [&](size_t i) -> uint32_t {
        const int8_t v = kSextetOf[in[i]];
        if (v < 0) throw notInAlphabet(i);
        return uint32_t(v);
    };
    if ((padding > 0 && (n + padding) % 4 != 0) || n % 4 == 1) {
        for (size_t i = 0; i < n; ++i) sextet(i); // a stray character is the better reason to give
        if (n % 4 == 1)
            throw InputError(where + ": " + std::to_string(n) + " base64 characters cannot encode whole bytes (4k + 1)");
        throw InputError(where + ": base64 padding leaves " + std::to_string(n + padding) + " characters, not a multiple of 4");
    }
    std::vector<unsigned char> out((n / 4) * 3 + (n % 4 == 0 ? 0 : n % 4 - 1));
    size_t o = 0, i = 0;
    for (; i + 4 <= n; i += 4) {
        const uint32_t v = sextet(i) << 18 | sextet(i + 1) << 12 | sextet(i + 2) << 6 | sextet(i + 3);
        out[o++] = uint8_t(v >> 16);
        out[o++] = uint8_t(v >> 8);
        out[o++] = uint8_t(v);
    }
    if (n - i >= 2) {
        uint32_t v = sextet(i) << 18 | sextet(i + 1) << 12;
        if (n - i == 3) v |= sextet(i + 2) << 6;
        out[o++] = uint8_t(v >> 16);
        if (n - i == 3) out[o++] = uint8_t(v >> 8);
    }
    return out;
}

const std::vector<unsigned char>* DataUriPayloads::find(const std::string& uri) const {
    const auto it = byStandIn.find(uri);
    return it == byStandIn.end() ? nullptr : &it->second;
}

DataUriPayloads takeDataUris(nlohmann::json& doc, const std::string& file) {
    DataUriPayloads payloads;
    for (const char* key : {"buffers", "images"}) {
        if (!doc.contains(key) || !doc[key].is_array()) continue;
        nlohmann::json& list = doc[key];
        for (size_t i = 0; i < list.size(); ++i) {
            nlohmann::json& item = list[i];
            if (!item.is_object() || !item.contains("uri") || !item["uri"].is_string()) continue;
            const std::string& uri = item["uri"].get_ref<const std::string&>();
            if (uri.rfind("data:", 0) != 0) continue;
            const std::string where = file + ": " + key + "[" + std::to_string(i) + "].uri";
            const size_t comma = uri.find(',');
            if (comma == std::string::npos) throw InputError(where + ": a data URI without a comma before its payload");
            std::vector<unsigned char> bytes = decodeBase64(std::string_view(uri).substr(comma + 1), where);
            if (std::string(key) == "buffers" && item.contains("byteLength") && item["byteLength"].is_number_unsigned() &&
                item["byteLength"].get<uint64_t>() != bytes.size())
                throw InputError(where + ": the data URI decodes to " + std::to_string(bytes.size()) +
                                 " bytes, the buffer's byteLength is " + std::to_string(item["byteLength"].get<uint64_t>()));
            if (bytes.empty()) throw InputError(where + ": the data URI holds no bytes");
            const std::string standIn = std::string("obscura-data:") + key + "/" + std::to_string(i);
            payloads.byStandIn.emplace(standIn, std::move(bytes));
            item["uri"] = standIn; // frees the base64 text
        }
    }
    return payloads;
}

} // namespace obscura::scene
