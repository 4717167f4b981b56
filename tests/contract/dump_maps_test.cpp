// --dump-maps writes each generated map as PNG in the colour mode's encoding: in sRGB mode the
// IEC 61966-2-1 curve (contract_scenes.h srgbEncode: linear 12.92 x below 0.0031308, else
// 1.055 x^(1/2.4) - 0.055), in legacy mode the linear value itself. A float map also gets its
// linear values as .hdr beside it; each PNG texel is checked against the encoding of its .hdr
// texel. The checked texels include dark ones where a gamma-2.2 curve is 3 or more 8-bit steps
// away (5511 of 2.3 million in showcase's maps), so such a curve in place of sRGB fails.
#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <stb_image.h>

#include "contract/contract_scenes.h"
#include "support/run_command.h"

namespace obscura::test {
namespace {

namespace fs = std::filesystem;

struct Checked {
    size_t maps = 0, texels = 0, beyondOneStep = 0;
    size_t gammaWouldDiffer = 0; // texels where 255 x^(1/2.2) is 3 or more steps from the sRGB value
};

Checked checkDump(const fs::path& dir, bool srgb) {
    Checked c;
    for (const auto& e : fs::directory_iterator(dir)) {
        if (e.path().extension() != ".hdr") continue;
        const fs::path png = fs::path(e.path()).replace_extension(".png");
        if (!fs::exists(png)) continue;
        int w = 0, h = 0, n = 0, pw = 0, ph = 0, pn = 0;
        float* linear = stbi_loadf(e.path().c_str(), &w, &h, &n, 4);
        stbi_uc* encoded = stbi_load(png.c_str(), &pw, &ph, &pn, 4);
        EXPECT_TRUE(linear && encoded) << e.path();
        if (!linear || !encoded) continue;
        EXPECT_EQ(w, pw);
        EXPECT_EQ(h, ph);
        c.maps++;
        for (size_t i = 0; i < size_t(w) * size_t(h); ++i) {
            const float* l = linear + i * 4;
            const double largest = std::max({l[0], l[1], l[2]});
            // Radiance HDR keeps 8 mantissa bits under one exponent shared by R, G and B, and
            // stb writes them truncated: a texel's linear value v lies in [v', v' + step) with v'
            // as read and step at most largest / 128. The PNG value is checked against the
            // encoding of that interval (one 8-bit step of rounding either side).
            const double step = largest / 128.0;
            for (int ch = 0; ch < 3; ++ch) {
                const double v = l[ch];
                if (!(v > 0) || v + step > 1.0) continue;
                auto encode = [&](double x) { return 255.0 * (srgb ? srgbEncode(x) : std::clamp(x, 0.0, 1.0)); };
                const double low = encode(v), high = encode(v + step);
                if (high - low > 2.0) continue; // too coarse to tell one curve from another
                const int actual = encoded[i * 4 + size_t(ch)];
                c.texels++;
                c.beyondOneStep += actual < low - 1.0 || actual > high + 1.0;
                if (srgb) {
                    auto gamma = [](double x) { return 255.0 * std::pow(x, 1 / 2.2); };
                    // A gamma-2.2 PNG would be outside the allowed interval by 2 or more steps.
                    c.gammaWouldDiffer += gamma(v + step) < low - 3.0 || gamma(v) > high + 3.0;
                }
            }
        }
        stbi_image_free(linear);
        stbi_image_free(encoded);
    }
    return c;
}

// The scene's maps (docs/scene-format.md) include float ones written with their .hdr twins.
void dumpAndCheck(const std::string& scene, const std::string& color) {
    const fs::path dir = fs::path(outputDir()) / ("dump_maps_" + color);
    fs::remove_all(dir);
    auto r = runCommand(binary("obscura-render") + " " + sourcePath(scene) + " -o " + (dir / "frame.png").string() +
                        " --width 64 --height 64 --color " + color + " --dump-maps " + (dir / "maps").string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const Checked c = checkDump(dir / "maps", color == "srgb");
    std::printf("  %s: %zu maps, %zu texel channels, %zu beyond one step; gamma 2.2 off by >= 3 in %zu\n", color.c_str(), c.maps,
                c.texels, c.beyondOneStep, c.gammaWouldDiffer);
    ASSERT_GT(c.maps, 0u) << "no float map with its .hdr in " << dir;
    EXPECT_GT(c.texels, 1000u);
    EXPECT_EQ(c.beyondOneStep, 0u) << "PNG texels not in the " << color << " encoding of the map's linear values";
    if (color == "srgb") {
        EXPECT_GT(c.gammaWouldDiffer, 10u) << "no texel dark enough to tell sRGB from gamma 2.2";
    }
}

TEST(DumpMaps, PngTexelsAreTheSrgbEncodingOfTheLinearMap) { dumpAndCheck("scenes/showcase.gltf", "srgb"); }

TEST(DumpMaps, PngTexelsAreTheLinearMapInLegacyMode) { dumpAndCheck("scenes/showcase.gltf", "legacy"); }

} // namespace
} // namespace obscura::test
