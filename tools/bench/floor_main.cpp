// obscura-bench-floor PHASE BYTES [FRAME.png]: one floor program of floors.cpp as a process of its own, run by
// obscura-bench's goals. It does not link the OpenGL peer (OSMesa), so it starts as obscura-render
// does: OSMesa links libLLVM, which the loader would otherwise map and relocate before the floor's
// timer starts, while lavapipe loads the same library inside vkCreateInstance, in the init phase.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>

#include "bench.h"
#include "util/heap_reuse.h"
#include "util/version.h"
#include "vk/context.h"

int main(int argc, char** argv) {
    if (argc == 2 && std::strcmp(argv[1], "--version") == 0) {
        std::printf("%s\n", obscura::versionText("obscura-bench-floor", obscura::VulkanContext::describeDefaultDevice()).c_str());
        return 0;
    }
    if (argc != 3 && argc != 4) {
        std::fprintf(stderr, "usage: obscura-bench-floor PHASE BYTES [FRAME.png] (PHASE: init, upload, upload-mips, draw, "
                             "readback; FRAME.png: the 1024x1024 frame the readback floor copies out and encodes)\n");
        return 2;
    }
    obscura::configureHeapForFewPageFaults(); // a floor is at least as well placed as obscura-render
    try {
        return obscura::bench::runFloorChild(argv[1], std::strtoull(argv[2], nullptr, 10), argc == 4 ? argv[3] : "");
    } catch (const std::exception& e) {
        std::fprintf(stderr, "obscura-bench-floor: %s\n", e.what());
        return 3;
    }
}
