#pragma once
// The sRGB transfer function (IEC 61966-2-1): the one definition the engine, the tools and the
// tests encode and decode with.

namespace obscura {

// Linear light to the sRGB-encoded value, both in [0, 1]; `linear` is clamped to [0, 1] first, and
// NaN encodes as 1 (a comparison counts it as far from any value).
double srgbEncode(double linear);
// The sRGB-encoded value in [0, 1] to linear light.
double srgbDecode(double encoded);

} // namespace obscura
