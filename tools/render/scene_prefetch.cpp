#include "scene_prefetch.h"

#include <chrono>

#include "render_job.h"

namespace obscura::render_tool {

ScenePrefetch::ScenePrefetch(const Arguments& args, const Job& job) {
    if (!job.refused.empty() || !job.skip.empty()) return;
    pending_ = std::async(std::launch::async, [path = job.scene, options = loadOptionsFor(args)] {
        const auto start = std::chrono::steady_clock::now();
        LoadedScene loaded{scene::loadScene(path, options)};
        loaded.loadMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        return loaded;
    });
}

} // namespace obscura::render_tool
