// alphaMode MASK against the contract's rule (glTF 2.0, 3.9.4: a fragment whose alpha is below
// alphaCutoff is discarded, one at or above it is drawn opaque): the box's texel alpha (and its
// baseColorFactor alpha) set one 8-bit step either side of several cutoffs. A cutoff that is
// halved, doubled, or taken from the texel alone fails one of the cases.
#include <gtest/gtest.h>

#include "contract/contract_scenes.h"
#include "support/test_gpu.h"

namespace obscura::test {
namespace {

constexpr uint32_t kSize = 64;

class AlphaMask : public GpuTest {
protected:
    // Pixels of the box (red) in a render of the unlit box straight ahead, its 1x1 texture's
    // alpha `texelAlpha` (0..255), its factor's alpha `factorAlpha`, cut off at `cutoff`.
    size_t boxPixels(const std::string& name, int texelAlpha, double factorAlpha, double cutoff) {
        ContractScene s("alpha_mask_" + name, glm::dmat3(1.0), 1.0, 1.0, {0.0, 0.0, -3.0});
        Rgba8Image texel{1, 1, {255, 255, 255, uint8_t(texelAlpha)}};
        const int image = s.image("alpha.png", texel);
        s.doc["samplers"] = {{{"magFilter", 9728}, {"minFilter", 9728}}};
        s.doc["textures"] = {{{"source", image}, {"sampler", 0}}};
        s.doc["extensionsUsed"].push_back("KHR_materials_unlit");
        auto& material = s.doc["materials"][0];
        material["extensions"]["KHR_materials_unlit"] = nlohmann::json::object();
        material["pbrMetallicRoughness"]["baseColorFactor"] = {1.0, 0.0, 0.0, factorAlpha};
        material["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
        material["alphaMode"] = "MASK";
        material["alphaCutoff"] = cutoff;
        RenderSettings settings;
        settings.width = kSize;
        settings.height = kSize;
        settings.color = ColorMode::Legacy; // black background, red box: no sRGB step between them
        const Rendered r = render(scene::loadScene(s.write()), settings);
        size_t red = 0, other = 0;
        for (size_t p = 0; p < r.image.pixels.size(); p += 4) {
            const uint8_t* px = &r.image.pixels[p];
            if (px[0] > 200 && px[1] < 30 && px[2] < 30)
                red++;
            else if (px[0] > 30 || px[1] > 30 || px[2] > 30)
                other++;
        }
        EXPECT_EQ(other, 0u) << name << ": pixels neither box nor background";
        return red;
    }
};

TEST_F(AlphaMask, TexelAlphaBelowTheCutoffIsDiscardedAndAtOrAboveItIsDrawn) {
    // (cutoff, the largest 8-bit alpha below it): 0.5 -> 127/255 = 0.498, 128/255 = 0.502.
    for (const auto& [cutoff, below] : {std::pair{0.5, 127}, std::pair{0.3, 76}, std::pair{0.81, 206}}) {
        const std::string at = std::to_string(int(cutoff * 100));
        EXPECT_EQ(boxPixels("below_" + at, below, 1.0, cutoff), 0u) << "alpha " << below << "/255 < cutoff " << cutoff;
        EXPECT_GT(boxPixels("above_" + at, below + 1, 1.0, cutoff), size_t(kSize * kSize / 20))
            << "alpha " << below + 1 << "/255 >= cutoff " << cutoff;
    }
}

TEST_F(AlphaMask, FactorAlphaTimesTexelAlphaIsWhatTheCutoffSees) {
    // 0.6 x 255/255 = 0.6 against 0.55 and 0.65; glTF's default cutoff is 0.5.
    EXPECT_GT(boxPixels("factor_above", 255, 0.6, 0.55), 0u);
    EXPECT_EQ(boxPixels("factor_below", 255, 0.6, 0.65), 0u);
    // The product: 0.6 x 204/255 = 0.48 < 0.5 although each alone is above.
    EXPECT_EQ(boxPixels("product_below", 204, 0.6, 0.5), 0u);
}

} // namespace
} // namespace obscura::test
