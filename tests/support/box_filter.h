#pragma once
// The reference of every mip test: the level below an aw x ah RGBA level, each texel the mean of
// the 2x2 texels of the level above it covers (2x1 where one side is already 1), as
// glGenerateMipmap makes it for even sizes, in double precision.
#include <algorithm>
#include <cstdint>
#include <functional>
#include <vector>

namespace obscura::test {

// above(x, y, c): channel c of texel (x, y) of the level above, in whatever space is averaged.
// Returns the level below, RGBA, row 0 first.
inline std::vector<double> boxFilteredLevel(uint32_t aw, uint32_t ah,
                                            const std::function<double(uint32_t x, uint32_t y, int c)>& above) {
    const uint32_t w = std::max(1u, aw / 2), h = std::max(1u, ah / 2);
    std::vector<double> out(size_t(w) * h * 4);
    for (uint32_t j = 0; j < h; ++j)
        for (uint32_t i = 0; i < w; ++i)
            for (int c = 0; c < 4; ++c) {
                double sum = 0;
                int n = 0;
                for (uint32_t y = j * ah / h; y < (j + 1) * ah / h; ++y)
                    for (uint32_t x = i * aw / w; x < (i + 1) * aw / w; ++x, ++n) sum += above(x, y, c);
                out[(size_t(j) * w + i) * 4 + size_t(c)] = sum / n;
            }
    return out;
}

} // namespace obscura::test
