#pragma once
// A job's scene read on a thread of its own: the first while the Vulkan device starts (loading
// lavapipe's libLLVM takes most of that and uses one core), each next one while the job before
// it renders. Reading a scene touches no Vulkan object, so the two run side by side on two
// cores; a scene's InputError reaches the job that asks for it, as if it had been read there.
#include <future>

#include "jobs.h"
#include "options.h"
#include "scene/gltf_loader.h"

namespace obscura::render_tool {

struct LoadedScene {
    scene::Scene scene;
    double loadMs = 0; // the read on its own thread, start to end
};

class ScenePrefetch {
public:
    ScenePrefetch() = default;
    // Starts reading job.scene unless the job is refused or skipped (then take() is never asked for).
    ScenePrefetch(const Arguments& args, const Job& job);
    bool started() const { return pending_.valid(); }
    // Waits for the read; rethrows what the loader threw.
    LoadedScene take() { return pending_.get(); }

private:
    std::future<LoadedScene> pending_; // its destructor waits for a read nobody took
};

} // namespace obscura::render_tool
