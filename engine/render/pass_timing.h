#pragma once
// One recorded pass of a frame and how long it took: what obscura-render --stats lists under
// "passes", the bench's per-pass times and the viewer's overlay.
#include <string>

namespace obscura {

struct PassTiming {
    std::string name;
    std::string kind; // "compute" or "graphics"
    double ms = 0;    // device time where timestamps exist, wall time otherwise
};

} // namespace obscura
