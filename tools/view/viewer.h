#pragma once
// The viewer: the window, the presenter, the overlay and the renderer of an edited copy of
// the scene, driven by mouse and keys or by a script. One frame: poll input, follow the
// window's size, renderFrame() into the offscreen target, present it with the overlay.
#include <chrono>
#include <memory>
#include <optional>
#include <utility>
#include <string>
#include <vector>

#include "effect_toggles.h"
#include "orbit_camera.h"
#include "overlay.h"
#include "present_path.h"
#include "preset_editor.h"
#include "script.h"
#include "window.h"

#include "render/render_plan.h"
#include "render/frame_renderer.h"
#include "scene/scene.h"
#include "vk/context.h"
#include "vk/shader_compiler.h"

namespace obscura::view {

struct ViewerOptions {
    std::string scene;
    uint32_t width = 1280, height = 720;
    int camera = -1;
    uint32_t samples = 1;
    std::string device;
    ColorMode color = ColorMode::Srgb;
    std::optional<LightingMode> lighting; // unset: the scene's default
    ToneMap toneMap = ToneMap::None;
    PresentModeChoice presentMode = PresentModeChoice::Fifo; // the swapchain path's
    PresentPath presentPath = PresentPath::Auto;
    bool validation = false;
    bool synchronizationValidation = false; // OBSCURA_SYNC_VALIDATION=1
    bool overlay = true;
    int frames = 0;         // > 0: render this many frames (after the script), then exit
    std::string screenshot; // with frames or a script: the last frame's PNG
    std::string script;
    std::string savePresetsTo; // F9 writes the scene with its presets here (empty: obscura-view-STEM.gltf/.glb)
    bool printFps = false;
    double spinDegrees = 0;                      // orbit this much per frame (benchmarks)
    double renderScale = 1;                      // render at this fraction of the window's size; the blit scales up
    std::optional<scene::Background> background; // --background: overrides the scene's

    // What the render plan takes from these options (before the effect toggles).
    PlanOptions planOptions() const;
};

// The window's first size: as given; else the missing side follows the camera's aspectRatio
// (width 1280 by default), as obscura-render's output does; without one, 1280x720. 0: not given.
std::pair<uint32_t, uint32_t> initialWindowSize(const scene::Scene& scene, int camera, uint32_t width, uint32_t height);

struct ViewerResult {
    uint32_t validationMessages = 0;
    uint64_t frames = 0;
};

class Viewer {
public:
    Viewer(const ViewerOptions& options, scene::Scene scene, std::vector<ScriptCommand> script);
    ~Viewer();
    ViewerResult run();

    // Input, from GLFW callbacks or the script.
    void onKey(int key, int mods);
    void onMouseButton(int button, int action, int mods);
    void onCursor(double x, double y);
    void onScroll(double dy);

private:
    void rebuildRenderer();
    void followWindowSize();
    bool runScriptUntilFrame(); // false once the script is done
    void renderAndPresent(const std::string& captureFile);
    void rotateFirstLight(double degrees);
    void applyPresetUnderCursor(presets::PresetKind kind);
    void savePresets();
    OverlayContent overlayContent() const;
    void noteFrameTime(double ms);
    float aspect() const;
    VkExtent2D renderSize() const; // the window's size times the render scale

    ViewerOptions options_;
    scene::Scene original_; // the file's scene, replaced when a preset edits it
    scene::Scene working_;
    std::vector<ScriptCommand> script_;
    size_t scriptCursor_ = 0;

    GlfwLibrary glfw_;
    Window window_;
    VulkanContext ctx_;
    ShaderCompiler compiler_;
    PresenterChoice presenting_; // its surface (swapchain path) outlives its presenter
    Presenter* presenter_ = nullptr;
    EffectToggles toggles_;
    PresetEditor presetEditor_;
    OrbitCamera camera_;
    std::vector<scene::Light> lights_;
    double renderScale_ = 1;
    RenderPlan plan_;
    std::unique_ptr<SceneResources> sceneResources_; // remade when a toggle changes the scene or plan
    std::unique_ptr<FrameRenderer> renderer_;        // resized with the window
    std::unique_ptr<CommandRunner> overlayRunner_;
    std::unique_ptr<Overlay> overlay_;

    VkExtent2D framebufferSize_{}; // the window's, from its size events (followWindowSize)

    // Mouse drag state.
    bool orbiting_ = false, panning_ = false;
    double lastX_ = 0, lastY_ = 0;

    // Frame timing: a running mean for the overlay, and every frame after the warm-up for --print-fps.
    using Clock = std::chrono::steady_clock;
    Clock::time_point lastFrame_{};
    double smoothedMs_ = 0;
    std::vector<double> frameMs_;
    double renderMsSum_ = 0, presentMsSum_ = 0; // over the frames in frameMs_
    double mapsMsSum_ = 0, sceneMsSum_ = 0;     // device time of map rebuilds and scene passes, same frames
    PresentTimings presentSum_;                 // the presenter's split, same frames
    uint64_t mapBuildsSum_ = 0;
    double lastRenderMs_ = 0, lastPresentMs_ = 0;
    uint64_t frames_ = 0;
    uint64_t framesSinceRebuild_ = 0;
    std::string pendingScreenshot_;
    Clock::time_point lastTitle_{};
};

} // namespace obscura::view
