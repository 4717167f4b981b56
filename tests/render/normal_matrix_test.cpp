// engine/render/normal_matrix.h: the inverse transpose, scaled by an exact power of two into
// [0.5, 1), so that the fragment shader's normalizeModerate sees normals of moderate length
// whatever the node's scale, and every normalised normal is the one the plain inverse
// transpose gives.
#include <cmath>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "render/normal_matrix.h"

namespace obscura::test {
namespace {

double largestElement(const glm::dmat3& m) {
    double largest = 0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) largest = std::max(largest, std::abs(m[c][r]));
    return largest;
}

TEST(NormalMatrix, IsTheInverseTransposeTimesAPowerOfTwoInTheUnitRange) {
    const glm::dmat3 rotation(glm::rotate(glm::dmat4(1), 0.7, glm::normalize(glm::dvec3(1, 2, 3))));
    for (double s : {1e-30, 1e-16, 0.3, 1.0, 7.0, 1e16, 1e30})
        for (const glm::dvec3& axes : {glm::dvec3(1, 1, 1), glm::dvec3(1, 1e-3, 40)}) {
            const glm::dmat3 m = rotation * glm::dmat3(glm::scale(glm::dmat4(1), s * axes));
            const glm::dmat3 plain = glm::transpose(glm::inverse(m));
            const glm::dmat3 scaled = normalMatrixOf(m);
            const double largest = largestElement(scaled);
            EXPECT_GE(largest, 0.5) << "scale " << s;
            EXPECT_LT(largest, 1.0) << "scale " << s;
            // The factor is the same for every element and a power of two: the float normals
            // the shader normalises differ from the plain ones by that exact factor.
            const double factor = scaled[0][0] / plain[0][0];
            int exponent = 0;
            EXPECT_EQ(std::frexp(factor, &exponent), 0.5) << "scale " << s;
            for (int c = 0; c < 3; ++c)
                for (int r = 0; r < 3; ++r) {
                    EXPECT_EQ(scaled[c][r], plain[c][r] * factor) << "scale " << s << " element " << c << r;
                    EXPECT_EQ(float(scaled[c][r]), std::ldexp(float(plain[c][r]), exponent - 1)) << "scale " << s;
                }
        }
}

TEST(NormalMatrix, SingularTransformIsLeftAsItsInverseTransposeGives) {
    // A zero scale has no inverse: the result is whatever glm's inverse gives (non-finite), unscaled.
    const glm::dmat3 m(glm::scale(glm::dmat4(1), glm::dvec3(0)));
    const glm::dmat3 plain = glm::transpose(glm::inverse(m));
    const glm::dmat3 scaled = normalMatrixOf(m);
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            EXPECT_TRUE(scaled[c][r] == plain[c][r] || (std::isnan(scaled[c][r]) && std::isnan(plain[c][r])));
}

} // namespace
} // namespace obscura::test
