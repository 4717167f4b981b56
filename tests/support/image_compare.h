#pragma once
// Golden-image checks for the render tests. The metric and its defaults are the engine's
// (engine/image/image_compare.h), the same code obscura-render --expect uses:
// per channel absolute difference d in 0..255; pass when mean(d) <= 0.5 and at most 0.2 % of
// pixels have a channel with d > 8.
// On failure the actual image and a diff image (|d| x 8) are written to $OBSCURA_TEST_OUTPUT.
// OBSCURA_UPDATE_GOLDENS=1 writes the actual image as the new golden instead of comparing.
#include <string>

#include <gtest/gtest.h>

#include "image/image_compare.h"
#include "image/image_io.h"

namespace obscura::test {

// Compares with tests/golden/<name>.png (or regenerates it); returns a gtest-ready message.
// An image that is one flat colour fails outright: a render test must not pass on a blank image.
::testing::AssertionResult matchesGolden(const std::string& name, const Rgba8Image& actual,
                                         const CompareTolerance& tolerance = {});

std::string outputDir();
std::string sourcePath(const std::string& relative);

} // namespace obscura::test
