#include "render/normal_matrix.h"

#include <algorithm>
#include <cmath>

namespace obscura {

glm::dmat3 normalMatrixOf(const glm::dmat3& m) {
    const glm::dmat3 n = glm::transpose(glm::inverse(m));
    double largest = 0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            if (std::isfinite(n[c][r])) largest = std::max(largest, std::abs(n[c][r]));
    if (largest == 0 || !std::isfinite(largest)) return n;
    int exponent = 0;
    std::frexp(largest, &exponent); // largest = f 2^exponent, f in [0.5, 1)
    return n * std::ldexp(1.0, -exponent);
}

} // namespace obscura
