// Built without OSMesa: no OpenGL peer.
#include "bench.h"

namespace obscura::bench {
bool GlPeer::available() { return false; }
Spread GlPeer::frameTimes(const scene::Scene&, const ViewSetup&, uint32_t, uint32_t, int, int, std::string& note) {
    note = "built without OSMesa";
    return {};
}
int runGlChild(const std::string&, uint32_t, const std::string&) { return 3; }
} // namespace obscura::bench
