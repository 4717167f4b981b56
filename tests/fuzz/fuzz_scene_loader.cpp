// libFuzzer target: scene loading from memory (the .glb container, JSON, accessors, images,
// the OBSCURA_* extensions, the node graph) and render-plan building. Any input must end in
// a Scene or an InputError: a crash, a sanitizer report, a hang or a std::bad_alloc is a bug.
//
// The input is tried as it is (its own magic decides .gltf or .glb). Relative URIs resolve
// inside $OBSCURA_FUZZ_FOLDER (tests/runners/fuzz.sh points it at a copy of the seed scenes' folders,
// so their textures load) or else an empty private folder.
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include "render/render_plan.h"
#include "scene/gltf_loader.h"
#include "util/error.h"
#include "util/log.h"

namespace {

const std::filesystem::path& folder() {
    static const std::filesystem::path dir = [] {
        const char* given = std::getenv("OBSCURA_FUZZ_FOLDER");
        if (given && *given) return std::filesystem::path(given);
        const char* tmp = std::getenv("TMPDIR");
        std::filesystem::path p =
            std::filesystem::path(tmp && *tmp ? tmp : "/tmp") / ("obscura-fuzz-" + std::to_string(getpid()));
        std::filesystem::create_directories(p);
        return p;
    }();
    return dir;
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    obscura::setLogLevel(obscura::LogLevel::Error); // warnings on every input would drown the fuzzer's output
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace obscura;
    const std::vector<unsigned char> bytes(data, data + size);
    scene::LoadOptions options;
    // Small limits keep each input fast; the checks are the same as with the defaults.
    options.memoryBudget = uint64_t(256) << 20;
    options.maxImageDimension = 4096;
    options.maxImagePixels = uint64_t(4) << 20;
    try {
        const scene::Scene scene = scene::loadSceneFromMemory(bytes, "fuzz.gltf", folder(), options);
        for (ColorMode color : {ColorMode::Srgb, ColorMode::Legacy}) {
            PlanOptions planOptions;
            planOptions.color = color;
            const RenderPlan plan = buildRenderPlan(scene, planOptions);
            (void)plan.describe();
        }
    } catch (const InputError&) {
        // the expected outcome for bad input
    }
    return 0;
}
