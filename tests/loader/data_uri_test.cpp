// The loader's own base64 decoder (engine/scene/data_uri) against the test vectors of RFC 4648,
// section 10, and against bytes encoded by Python's base64 module (tools/dev/scenegen writes every
// data URI of tests/data and scenes/ with it); its refusals name the character and position.
#include <gtest/gtest.h>

#include "scene/data_uri.h"
#include "scene/gltf_loader.h"
#include "support/expect_input_error.h"
#include "support/image_compare.h"

namespace obscura::test {
namespace {

std::string decoded(const std::string& text) {
    const std::vector<unsigned char> bytes = scene::decodeBase64(text, "test");
    return std::string(bytes.begin(), bytes.end());
}

TEST(DataUri, DecodesTheTestVectorsOfRfc4648) {
    EXPECT_EQ(decoded(""), "");
    EXPECT_EQ(decoded("Zg=="), "f");
    EXPECT_EQ(decoded("Zm8="), "fo");
    EXPECT_EQ(decoded("Zm9v"), "foo");
    EXPECT_EQ(decoded("Zm9vYg=="), "foob");
    EXPECT_EQ(decoded("Zm9vYmE="), "fooba");
    EXPECT_EQ(decoded("Zm9vYmFy"), "foobar");
    // Padding is optional, as tinygltf's own decoder allows.
    EXPECT_EQ(decoded("Zm9vYg"), "foob");
    EXPECT_EQ(decoded("Zm9vYmE"), "fooba");
}

TEST(DataUri, DecodesEveryByteValueAsPythonEncodesThem) {
    // python3 -c "import base64; print(base64.b64encode(bytes(range(256))).decode())"
    const std::string python =
        "AAECAwQFBgcICQoLDA0ODxAREhMUFRYXGBkaGxwdHh8gISIjJCUmJygpKissLS4vMDEyMzQ1Njc4OTo7PD0+P0BBQkNERUZHSElKS0xNTk9QUV"
        "JTVFVWV1hZWltcXV5fYGFiY2RlZmdoaWprbG1ub3BxcnN0dXZ3eHl6e3x9fn+AgYKDhIWGh4iJiouMjY6PkJGSk5SVlpeYmZqbnJ2en6ChoqOk"
        "paanqKmqq6ytrq+wsbKztLW2t7i5uru8vb6/wMHCw8TFxsfIycrLzM3Oz9DR0tPU1dbX2Nna29zd3t/g4eLj5OXm5+jp6uvs7e7v8PHy8/T19v"
        "f4+fr7/P3+/w==";
    const std::vector<unsigned char> bytes = scene::decodeBase64(python, "test");
    ASSERT_EQ(bytes.size(), 256u);
    for (int i = 0; i < 256; ++i) EXPECT_EQ(int(bytes[i]), i) << "byte " << i;
}

TEST(DataUri, RefusesWhatIsNotBase64AndSaysWhere) {
    expectInputError([] { scene::decodeBase64("Zm9v*mFy", "buffers[0].uri"); },
                     {"buffers[0].uri", "'*' at character 4", "not in the base64 alphabet"}, "a '*' was accepted");
    expectInputError([] { scene::decodeBase64("Zm9v\nYmFy", "images[2].uri"); }, {"images[2].uri", "0x0a at character 4"},
                     "a line break was accepted");
    expectInputError([] { scene::decodeBase64("Zm9vY", "x"); }, {"5 base64 characters cannot encode whole bytes"},
                     "a 4k + 1 length was accepted");
    expectInputError([] { scene::decodeBase64("Zm=v", "x"); }, {"'=' at character 2"}, "padding inside a group was accepted");
    expectInputError([] { scene::decodeBase64("Zg=", "x"); }, {"padding leaves 3 characters"},
                     "a short padded group was accepted");
}

TEST(DataUri, ReplacesEachDataUriByAStandInServedFromMemory) {
    nlohmann::json doc =
        nlohmann::json::parse(R"({"buffers": [{"byteLength": 3, "uri": "data:application/octet-stream;base64,Zm9v"},
        {"byteLength": 4, "uri": "outside.bin"}], "images": [{"uri": "data:image/png;base64,Zm9vYmFy"}]})");
    const scene::DataUriPayloads payloads = scene::takeDataUris(doc, "scene.gltf");
    EXPECT_EQ(doc["buffers"][0]["uri"], "obscura-data:buffers/0");
    EXPECT_EQ(doc["buffers"][1]["uri"], "outside.bin");
    EXPECT_EQ(doc["images"][0]["uri"], "obscura-data:images/0");
    ASSERT_NE(payloads.find("obscura-data:buffers/0"), nullptr);
    EXPECT_EQ(std::string(payloads.find("obscura-data:buffers/0")->begin(), payloads.find("obscura-data:buffers/0")->end()),
              "foo");
    EXPECT_EQ(payloads.find("obscura-data:images/0")->size(), 6u);
    EXPECT_EQ(payloads.find("outside.bin"), nullptr);
}

TEST(DataUri, AStandInWrittenInAFileIsRefusedAsAUriScheme) {
    // A file cannot name a stand-in itself: its URIs with a scheme are refused before decoding.
    const std::string text = R"({"asset": {"version": "2.0"}, "buffers": [{"byteLength": 3, "uri": "obscura-data:buffers/0"}]})";
    expectInputError([&] { scene::loadSceneFromMemory(std::vector<unsigned char>(text.begin(), text.end()), "x.gltf", "."); },
                     {"x.gltf", "buffers[0].uri", "has a URI scheme"}, "a stand-in URI in the file was accepted");
}

} // namespace
} // namespace obscura::test
