// Readback in bands of rows (vk/commands.h readImageBands) against a pattern uploaded from a
// closed form: every band size, the remainder band included, gives each row once, in order,
// with the texels that were uploaded.
#include <gtest/gtest.h>

#include <stdexcept>

#include "support/test_gpu.h"
#include "vk/commands.h"
#include "vk/resources.h"

namespace obscura::test {
namespace {

uint8_t texel(uint32_t x, uint32_t y, uint32_t channel) { return uint8_t((x * 7 + y * 13 + channel * 61) ^ (y >> 2)); }

class ReadbackBands : public GpuTest {
protected:
    // An RGBA8 image of width x height holding `texels`, in SHADER_READ_ONLY_OPTIMAL.
    Image imageHolding(CommandRunner& runner, uint32_t width, uint32_t height, const std::vector<uint8_t>& texels) {
        ImageDesc desc;
        desc.width = width;
        desc.height = height;
        desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
        Image image = createImage(context(), desc);
        uploadImage(runner, image, texels.data(), texels.size());
        return image;
    }
};

TEST_F(ReadbackBands, EveryBandSizeGivesEachRowOnceInOrder) {
    const uint32_t width = 37, height = 29; // 29 rows: bands of 4 or 8 rows leave a remainder
    const size_t rowBytes = size_t(width) * 4;
    std::vector<uint8_t> pattern(rowBytes * height);
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x)
            for (uint32_t c = 0; c < 4; ++c) pattern[y * rowBytes + x * 4 + c] = texel(x, y, c);
    CommandRunner runner(context());
    Image image = imageHolding(runner, width, height, pattern);

    // 1 byte asks for less than a row (one row a band); the largest takes the image in one.
    for (size_t bandBytes : {size_t(1), rowBytes, rowBytes * 4, rowBytes * 8 + 5, rowBytes * 1000}) {
        std::vector<uint8_t> read;
        std::vector<uint32_t> firstRows;
        size_t largestBand = 0;
        readImageBands(runner, image, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, bandBytes,
                       [&](const uint8_t* rows, uint32_t firstRow, uint32_t rowCount) {
                           EXPECT_EQ(firstRow, uint32_t(read.size() / rowBytes)) << "bands follow each other";
                           firstRows.push_back(firstRow);
                           largestBand = std::max(largestBand, size_t(rowCount));
                           read.insert(read.end(), rows, rows + rowCount * rowBytes);
                       });
        const size_t bandRows = std::clamp<size_t>(bandBytes / rowBytes, 1, height);
        EXPECT_EQ(firstRows.size(), (height + bandRows - 1) / bandRows) << bandBytes << " bytes a band";
        EXPECT_EQ(largestBand, bandRows) << bandBytes << " bytes a band";
        ASSERT_EQ(read.size(), pattern.size()) << bandBytes << " bytes a band";
        EXPECT_TRUE(read == pattern) << bandBytes << " bytes a band: texels differ from the uploaded pattern";
    }
    // The image is left in its layout: a whole readback still sees the pattern.
    EXPECT_TRUE(readImage(runner, image, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL) == pattern);
}

// A sink that fails part-way (a full disk while the PNG is written) leaves through the
// exception with no copy still running into the staging buffer it frees (the validation layer
// would report that), and the device is ready for the next readback.
TEST_F(ReadbackBands, ASinkThatThrowsLeavesNoCopyRunning) {
    const uint32_t width = 16, height = 12;
    const size_t rowBytes = size_t(width) * 4;
    std::vector<uint8_t> pattern(rowBytes * height);
    for (size_t i = 0; i < pattern.size(); ++i) pattern[i] = uint8_t(i * 7);
    CommandRunner runner(context());
    Image image = imageHolding(runner, width, height, pattern);
    for (uint32_t failingBand : {0u, 1u, 5u}) {
        uint32_t bandsSeen = 0;
        EXPECT_THROW(readImageBands(runner, image, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, rowBytes * 2,
                                    [&](const uint8_t*, uint32_t, uint32_t) {
                                        if (bandsSeen++ == failingBand) throw std::runtime_error("sink failed");
                                    }),
                     std::runtime_error)
            << "band " << failingBand;
        EXPECT_EQ(bandsSeen, failingBand + 1);
    }
    EXPECT_TRUE(readImage(runner, image, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL) == pattern);
}

} // namespace
} // namespace obscura::test
