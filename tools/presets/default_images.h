#pragma once
// The images a preset uses when the user gives none, as PNG bytes: a height map of round bumps
// (bump) and a checker with a white border (projective; the border is what a clamped lookup
// repeats outside the projector's frustum, and white leaves MODULATE's colour as it was).
#include <cstdint>
#include <vector>

namespace obscura::presets {

std::vector<uint8_t> defaultBumpHeightPng();
std::vector<uint8_t> defaultProjectorImagePng();

} // namespace obscura::presets
