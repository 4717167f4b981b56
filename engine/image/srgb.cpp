#include "image/srgb.h"

#include <algorithm>
#include <cmath>

namespace obscura {

double srgbEncode(double linear) {
    linear = std::isnan(linear) ? 1.0 : std::clamp(linear, 0.0, 1.0);
    return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

double srgbDecode(double encoded) { return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4); }

} // namespace obscura
