#include "viewer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <sstream>

#include <GLFW/glfw3.h>

#include "image/image_io.h"
#include "util/error.h"
#include "util/log.h"
#include "vk/commands.h"

namespace obscura::view {
namespace {

constexpr uint64_t kWarmupFrames = 5; // frames after a (re)build that JIT shaders and fault in memory
constexpr double kOrbitDegreesPerPixel = 0.3;
constexpr double kLightStepDegrees = 15.0;

ContextOptions contextOptions(const ViewerOptions& options, const GlfwLibrary& glfw) {
    ContextOptions c;
    c.validation = options.validation;
    c.synchronizationValidation = options.synchronizationValidation;
    c.deviceFilter = options.device;
    c.instanceExtensions = glfw.requiredInstanceExtensions();
    c.swapchain = true;
    return c;
}

VkExtent2D framebufferExtent(const Window& window) {
    int w = 0, h = 0;
    window.framebufferSize(w, h);
    return {uint32_t(std::max(w, 0)), uint32_t(std::max(h, 0))};
}

Viewer* viewerOf(GLFWwindow* window) { return static_cast<Viewer*>(glfwGetWindowUserPointer(window)); }

const char* kHelp = "left drag: orbit    right or shift+left drag: pan    wheel: zoom\n"
                    "1-9: the scene's cameras    0 or R: back to the start camera\n"
                    "L / shift+L: turn the first light    S: render scale    H: overlay    P or F12: screenshot\n"
                    "letters listed under effects: toggle them    Esc: quit\n"
                    "F1-F8: apply a preset to the material under the cursor (chrome-sphere, chrome-cube, contours,\n"
                    "texture-shading, skin, phong-map, bump, projective from the camera)    F9: save the scene with them";

} // namespace

PlanOptions ViewerOptions::planOptions() const {
    PlanOptions plan;
    plan.color = color;
    plan.lighting = lighting;
    plan.toneMap = toneMap;
    plan.samples = samples;
    plan.background = background;
    return plan;
}

std::pair<uint32_t, uint32_t> initialWindowSize(const scene::Scene& scene, int camera, uint32_t width, uint32_t height) {
    if (width && height) return {width, height};
    const bool cameraAspect = !scene.cameras.empty() && camera < int(scene.cameras.size()) &&
                              scene.cameras[size_t(std::max(camera, 0))].type == scene::Camera::Type::Perspective &&
                              scene.cameras[size_t(std::max(camera, 0))].aspectRatio > 0;
    if (!cameraAspect) return {width ? width : 1280, height ? height : 720};
    const OutputSize size =
        height ? outputSize(scene, camera, std::nullopt, height) : outputSize(scene, camera, width ? width : 1280u, std::nullopt);
    return {size.width, size.height};
}

Viewer::Viewer(const ViewerOptions& options, scene::Scene scene, std::vector<ScriptCommand> script)
    : options_(options), original_(std::move(scene)), script_(std::move(script)),
      window_(int(options.width), int(options.height), "obscura-view: " + options.scene), ctx_(contextOptions(options_, glfw_)),
      presenting_(choosePresenter(ctx_, window_, options.presentPath, options.color == ColorMode::Srgb, options.presentMode,
                                  VkExtent2D{options.width, options.height})),
      presenter_(presenting_.presenter.get()), toggles_(original_), presetEditor_(options.scene, options.savePresetsTo) {
    std::printf("obscura-view: present path: %s; %s\n", presenter_->describe().c_str(), presenting_.reason.c_str());
    lights_ = original_.lights;
    renderScale_ = options.renderScale;
    camera_.reset(original_, options.camera);

    // The viewer's callbacks first: ImGui's GLFW backend chains to them.
    glfwSetWindowUserPointer(window_.handle(), this);
    glfwSetKeyCallback(window_.handle(), [](GLFWwindow* w, int key, int, int action, int mods) {
        // Held keys repeat only where repeating means something (turning the light); a held
        // toggle key would rebuild the renderer over and over.
        if (action == GLFW_PRESS || (action == GLFW_REPEAT && key == GLFW_KEY_L)) viewerOf(w)->onKey(key, mods);
    });
    glfwSetMouseButtonCallback(window_.handle(), [](GLFWwindow* w, int button, int action, int mods) {
        viewerOf(w)->onMouseButton(button, action, mods);
    });
    glfwSetCursorPosCallback(window_.handle(), [](GLFWwindow* w, double x, double y) { viewerOf(w)->onCursor(x, y); });
    glfwSetScrollCallback(window_.handle(), [](GLFWwindow* w, double, double dy) { viewerOf(w)->onScroll(dy); });
    // The size as the window system reports it in events: asking for it each frame
    // (glfwGetFramebufferSize) is a round trip that waits for the X server to finish the
    // previous frame's image.
    framebufferSize_ = framebufferExtent(window_);
    glfwSetFramebufferSizeCallback(window_.handle(), [](GLFWwindow* w, int width, int height) {
        viewerOf(w)->framebufferSize_ = {uint32_t(std::max(width, 0)), uint32_t(std::max(height, 0))};
    });

    overlayRunner_ = std::make_unique<CommandRunner>(ctx_);
    overlay_ = std::make_unique<Overlay>(ctx_, *overlayRunner_, window_.handle(), presenter_->overlayPass(),
                                         presenter_->minImageCount(), presenter_->imageCount());
    overlay_->setVisible(options.overlay);
    rebuildRenderer();
}

Viewer::~Viewer() {
    vkDeviceWaitIdle(ctx_.device());
    overlay_.reset();
    renderer_.reset();
    sceneResources_.reset();
}

float Viewer::aspect() const {
    const VkExtent2D e = presenter_->extent();
    return float(e.width) / float(std::max(e.height, 1u));
}

void Viewer::rebuildRenderer() {
    renderer_.reset(); // waits for the device: the presenter's last copy read its target
    sceneResources_.reset();
    working_ = toggles_.apply(original_);
    plan_ = buildRenderPlan(working_, toggles_.planOptions(options_.planOptions()));
    RenderOptions renderOptions;
    const VkExtent2D size = renderSize();
    renderOptions.width = size.width;
    renderOptions.height = size.height;
    renderOptions.camera = camera_.cameraIndex();
    // The presented image's channel order: the presenter then copies the target instead of blitting it.
    renderOptions.bgraTarget = isBgra(presenter_->format());
    sceneResources_ = std::make_unique<SceneResources>(ctx_, compiler_, working_, plan_);
    renderer_ = std::make_unique<FrameRenderer>(*sceneResources_, renderOptions);
    framesSinceRebuild_ = 0;
}

void Viewer::followWindowSize() {
    // Minimised: nothing to present to until the window comes back.
    while ((framebufferSize_.width == 0 || framebufferSize_.height == 0) && !window_.shouldClose()) glfwWaitEvents();
    const VkExtent2D fb = framebufferSize_;
    if (window_.shouldClose()) return;
    if (fb.width != presenter_->extent().width || fb.height != presenter_->extent().height) {
        presenter_->recreate(fb);
        overlay_->setMinImageCount(presenter_->minImageCount());
    }
    const VkExtent2D r = renderSize();
    if (renderer_->target().width != r.width || renderer_->target().height != r.height) {
        renderer_->resizeTarget(r.width, r.height); // uploads nothing: the scene and maps stay
    }
}

VkExtent2D Viewer::renderSize() const {
    const VkExtent2D e = presenter_->extent();
    if (renderScale_ >= 1.0) return e;
    return {std::max(1u, uint32_t(std::lround(e.width * renderScale_))),
            std::max(1u, uint32_t(std::lround(e.height * renderScale_)))};
}

void Viewer::rotateFirstLight(double degrees) {
    if (lights_.empty()) return;
    scene::Light& light = lights_[0];
    const double a = degrees * 3.14159265358979323846 / 180.0;
    const double c = std::cos(a), s = std::sin(a);
    auto aboutY = [&](glm::vec3 v) { return glm::vec3(float(c * v.x + s * v.z), v.y, float(-s * v.x + c * v.z)); };
    light.direction = aboutY(light.direction);
    if (light.type != scene::Light::Type::Directional) {
        const glm::vec3 center = (original_.boundsMin + original_.boundsMax) * 0.5f;
        light.position = center + aboutY(light.position - center);
    }
}

void Viewer::onKey(int key, int mods) {
    if (overlay_ && overlay_->wantsKeyboard()) return;
    const bool shift = (mods & GLFW_MOD_SHIFT) != 0;
    if (key == GLFW_KEY_ESCAPE) {
        window_.requestClose();
    } else if (key >= GLFW_KEY_1 && key <= GLFW_KEY_9) {
        const int index = key - GLFW_KEY_1;
        if (index < int(original_.cameras.size()))
            camera_.reset(original_, index);
        else
            logMessage(LogLevel::Warn, "the scene has no camera " + std::to_string(index));
    } else if (key == GLFW_KEY_0 || key == GLFW_KEY_R) {
        camera_.reset(original_, options_.camera);
    } else if (key == GLFW_KEY_L) {
        rotateFirstLight(shift ? -kLightStepDegrees : kLightStepDegrees);
    } else if (key == GLFW_KEY_S) {
        // 1 -> 3/4 -> 1/2 -> 1: fewer pixels to shade while exploring; the blit scales up.
        renderScale_ = renderScale_ > 0.8 ? 0.75 : renderScale_ > 0.6 ? 0.5 : 1.0;
    } else if (key == GLFW_KEY_H) {
        overlay_->setVisible(!overlay_->visible());
    } else if (key == GLFW_KEY_P || key == GLFW_KEY_F12) {
        pendingScreenshot_ = "obscura-view-" + std::to_string(frames_) + ".png";
    } else if (const auto preset = PresetEditor::presetForKey(key)) {
        applyPresetUnderCursor(*preset);
    } else if (PresetEditor::isSaveKey(key)) {
        savePresets();
    } else if (key >= GLFW_KEY_A && key <= GLFW_KEY_Z) {
        const char letter = char('A' + (key - GLFW_KEY_A));
        if (!toggles_.flip(letter)) return;
        try {
            rebuildRenderer();
        } catch (const InputError& e) {
            logMessage(LogLevel::Warn, std::string("toggle ") + letter + " left the scene unrenderable, undone: " + e.what());
            toggles_.flip(letter);
            rebuildRenderer();
        }
    }
}

void Viewer::applyPresetUnderCursor(presets::PresetKind kind) {
    const VkExtent2D extent = presenter_->extent();
    const ViewSetup view = camera_.view(aspect());
    const auto picked = presetEditor_.pick(working_, view, lastX_, lastY_, extent.width, extent.height);
    if (!picked) {
        logMessage(LogLevel::Warn, "no surface under the cursor to apply the preset to");
        return;
    }
    scene::Scene before = original_;
    try {
        original_ = presetEditor_.apply(kind, *picked, original_, view, camera_.pivot());
    } catch (const InputError& e) {
        logMessage(LogLevel::Warn, std::string("the preset was not applied: ") + e.what());
        return;
    }
    toggles_ = EffectToggles(original_);
    presetEditor_.sceneChanged();
    try {
        rebuildRenderer();
        std::printf("obscura-view: %s\n", presetEditor_.lastChange().c_str());
    } catch (const InputError& e) {
        logMessage(LogLevel::Warn, std::string("the preset left the scene unrenderable, undone: ") + e.what());
        presetEditor_.undo();
        original_ = std::move(before);
        toggles_ = EffectToggles(original_);
        presetEditor_.sceneChanged();
        rebuildRenderer();
    }
}

void Viewer::savePresets() {
    try {
        const std::filesystem::path file = presetEditor_.save();
        std::printf("obscura-view: wrote %s\n", file.string().c_str());
    } catch (const std::exception& e) {
        logMessage(LogLevel::Warn, std::string("the scene was not saved: ") + e.what());
    }
}

void Viewer::onMouseButton(int button, int action, int mods) {
    if (action == GLFW_PRESS && overlay_->wantsMouse()) return;
    const bool pressed = action == GLFW_PRESS;
    if (button == GLFW_MOUSE_BUTTON_LEFT) {
        const bool shift = (mods & GLFW_MOD_SHIFT) != 0;
        orbiting_ = pressed && !shift;
        panning_ = pressed && shift;
    } else if (button == GLFW_MOUSE_BUTTON_RIGHT || button == GLFW_MOUSE_BUTTON_MIDDLE) {
        panning_ = pressed;
        orbiting_ = false;
    }
    // lastX_/lastY_ follow the cursor callback; asking the X server (glfwGetCursorPos) could
    // disagree with the events already delivered.
}

void Viewer::onCursor(double x, double y) {
    const double dx = x - lastX_, dy = y - lastY_;
    lastX_ = x;
    lastY_ = y;
    if (orbiting_) camera_.orbit(-dx * kOrbitDegreesPerPixel, -dy * kOrbitDegreesPerPixel);
    if (panning_) camera_.pan(dx, dy, double(presenter_->extent().height));
}

void Viewer::onScroll(double dy) {
    if (overlay_->wantsMouse()) return;
    camera_.zoom(std::pow(0.9, dy));
}

OverlayContent Viewer::overlayContent() const {
    OverlayContent c;
    c.frameMs = smoothedMs_;
    c.renderMs = lastRenderMs_;
    c.presentMs = lastPresentMs_;
    c.present = presenter_->lastTimings();
    c.presentSplit = presenter_->describeTimings(c.present);
    for (const auto& pass : renderer_->lastPasses()) {
        if (pass.kind == "compute") {
            c.mapsMs += pass.ms;
            ++c.mapBuilds;
        } else {
            c.sceneMs += pass.ms;
        }
    }
    c.fps = smoothedMs_ > 0 ? 1000.0 / smoothedMs_ : 0;
    c.device = ctx_.deviceName();
    std::ostringstream status;
    status << presenter_->extent().width << "x" << presenter_->extent().height << ", present path: " << presenter_->describe()
           << "\ncamera: "
           << (original_.cameras.empty() ? std::string("framing of the bounds")
                                         : "scene camera " + std::to_string(std::max(camera_.cameraIndex(), 0)))
           << (camera_.moved() ? " (orbited)" : "") << "\n";
    if (lights_.empty())
        status << "light: headlight (the scene has none)";
    else {
        const auto& l = lights_[0];
        char text[160];
        if (l.type == scene::Light::Type::Directional)
            std::snprintf(text, sizeof(text), "first light: directional, towards (%.2f %.2f %.2f)", l.direction.x, l.direction.y,
                          l.direction.z);
        else
            std::snprintf(text, sizeof(text), "first light: %s at (%.2f %.2f %.2f)",
                          l.type == scene::Light::Type::Point ? "point" : "spot", l.position.x, l.position.y, l.position.z);
        status << text;
    }
    c.status = status.str();
    c.plan = plan_.describe();
    char scale[96];
    std::snprintf(scale, sizeof(scale), "S  render scale %.2f (%ux%u)\n", renderScale_, renderer_->target().width,
                  renderer_->target().height);
    c.toggles = toggles_.describe() + scale + "samples: " + std::to_string(renderer_->target().samples) + "x\nlighting: " +
                (plan_.lighting == LightingMode::Gl    ? "gl (OpenGL 2.1, per vertex)"
                 : plan_.lighting == LightingMode::Pbr ? "pbr (glTF's BRDF, image-based light)"
                                                       : "fragment (per pixel)") +
                (presetEditor_.edited() ? "\npreset: " + presetEditor_.lastChange() + " (F9 saves)" : std::string());
    c.help = kHelp;
    return c;
}

void Viewer::noteFrameTime(double ms) {
    smoothedMs_ = smoothedMs_ == 0 ? ms : smoothedMs_ * 0.9 + ms * 0.1;
    if (framesSinceRebuild_ > kWarmupFrames) {
        frameMs_.push_back(ms);
        renderMsSum_ += lastRenderMs_;
        presentMsSum_ += lastPresentMs_;
        presentSum_ += presenter_->lastTimings();
        for (const auto& pass : renderer_->lastPasses()) {
            if (pass.kind == "compute")
                mapsMsSum_ += pass.ms, ++mapBuildsSum_;
            else
                sceneMsSum_ += pass.ms;
        }
    }
    const auto now = Clock::now();
    if (now - lastTitle_ > std::chrono::milliseconds(500)) {
        char title[256];
        std::snprintf(title, sizeof(title), "obscura-view: %s - %.2f ms (%.1f fps)", options_.scene.c_str(), smoothedMs_,
                      smoothedMs_ > 0 ? 1000.0 / smoothedMs_ : 0.0);
        window_.setTitle(title);
        lastTitle_ = now;
    }
}

void Viewer::renderAndPresent(const std::string& captureFile) {
    glfwPollEvents();
    if (options_.spinDegrees != 0) camera_.orbit(options_.spinDegrees, 0);
    for (int attempt = 0; attempt < 4 && !window_.shouldClose(); ++attempt) {
        followWindowSize();
        if (window_.shouldClose()) return;
        renderer_->setView(camera_.view(aspect()));
        sceneResources_->setLights(lights_);
        const auto renderStart = Clock::now();
        renderer_->renderFrame();
        const auto presentStart = Clock::now();
        lastRenderMs_ = std::chrono::duration<double, std::milli>(presentStart - renderStart).count();
        overlay_->build(overlayContent());
        const bool capture = !captureFile.empty();
        const auto result = presenter_->present(
            renderer_->target().color, [&](VkCommandBuffer cmd) { overlay_->draw(cmd); }, capture);
        lastPresentMs_ = std::chrono::duration<double, std::milli>(Clock::now() - presentStart).count();
        if (result == Presenter::Result::NotPresented) {
            framebufferSize_ = framebufferExtent(window_);
            presenter_->recreate(framebufferSize_);
            continue;
        }
        if (capture) {
            writePng(captureFile, presenter_->takeCapture());
            std::printf("obscura-view: wrote %s\n", captureFile.c_str());
        }
        if (result == Presenter::Result::PresentedStale) {
            framebufferSize_ = framebufferExtent(window_);
            presenter_->recreate(framebufferSize_);
        }
        break;
    }
    frames_++;
    framesSinceRebuild_++;
    const auto now = Clock::now();
    if (frames_ > 1) noteFrameTime(std::chrono::duration<double, std::milli>(now - lastFrame_).count());
    lastFrame_ = now;
}

bool Viewer::runScriptUntilFrame() {
    while (scriptCursor_ < script_.size()) {
        const ScriptCommand& c = script_[scriptCursor_++];
        if (c.name == "frame") {
            const int n = c.numbers.empty() ? 1 : int(c.numbers[0]);
            for (int i = 0; i < n && !window_.shouldClose(); ++i) {
                renderAndPresent(pendingScreenshot_);
                pendingScreenshot_.clear();
            }
            return true;
        }
        if (c.name == "orbit")
            camera_.orbit(c.numbers[0], c.numbers[1]);
        else if (c.name == "pan")
            camera_.pan(c.numbers[0], c.numbers[1], double(presenter_->extent().height));
        else if (c.name == "zoom")
            camera_.zoom(c.numbers[0]);
        else if (c.name == "key") {
            int key = 0, mods = 0;
            parseKeyName(c.args[0], key, mods);
            onKey(key, mods);
        } else if (c.name == "camera")
            onKey(GLFW_KEY_1 + int(c.numbers[0]), 0);
        else if (c.name == "light")
            rotateFirstLight(c.numbers[0]);
        else if (c.name == "resize")
            window_.resize(int(c.numbers[0]), int(c.numbers[1]));
        else if (c.name == "cursor")
            onCursor(c.numbers[0], c.numbers[1]);
        else if (c.name == "screenshot")
            pendingScreenshot_ = c.args[0];
        else if (c.name == "sleep") {
            const auto until = Clock::now() + std::chrono::duration<double, std::milli>(c.numbers[0]);
            while (Clock::now() < until && !window_.shouldClose())
                glfwWaitEventsTimeout(std::chrono::duration<double>(until - Clock::now()).count());
        }
    }
    return false;
}

ViewerResult Viewer::run() {
    const bool scripted = !script_.empty() || options_.frames > 0;
    lastFrame_ = Clock::now();
    if (scripted) {
        while (!window_.shouldClose() && runScriptUntilFrame()) {}
        const int n = options_.frames > 0 ? options_.frames : 1;
        for (int i = 0; i < n && !window_.shouldClose(); ++i) {
            const bool last = i == n - 1;
            renderAndPresent(!pendingScreenshot_.empty() ? pendingScreenshot_ : last ? options_.screenshot : "");
            pendingScreenshot_.clear();
        }
    } else {
        while (!window_.shouldClose()) {
            const std::string capture = std::move(pendingScreenshot_);
            pendingScreenshot_.clear();
            renderAndPresent(capture);
        }
    }
    vkDeviceWaitIdle(ctx_.device());
    const VkExtent2D extent = presenter_->extent();
    const std::string presentPath = presenter_->describe() + "; " + presenting_.reason;
    const std::string presentSplit =
        frameMs_.empty() ? "" : presenter_->describeTimings(presentSum_.dividedBy(double(frameMs_.size())));
    const char* copyVerb = presentSum_.blitted ? "blit" : "copy";
    // Release every Vulkan object now, so messages about their destruction are counted.
    overlay_.reset();
    overlayRunner_.reset();
    renderer_.reset();
    sceneResources_.reset();
    presenter_ = nullptr;
    presenting_.presenter.reset();
    presenting_.surface.reset();

    if (options_.printFps) {
        if (frameMs_.empty()) {
            std::printf("obscura-view: fps: not measured (%llu frames, fewer than the %llu warm-up frames)\n",
                        (unsigned long long)frames_, (unsigned long long)kWarmupFrames + 2);
        } else {
            std::vector<double> sorted = frameMs_;
            std::sort(sorted.begin(), sorted.end());
            const double mean = std::accumulate(frameMs_.begin(), frameMs_.end(), 0.0) / double(frameMs_.size());
            const double n = double(frameMs_.size());
            std::printf("obscura-view: fps %.1f (mean %.2f ms, median %.2f ms over %zu frames after warm-up; of which "
                        "renderFrame %.2f ms (device: maps %.2f ms, %.2f rebuilds a frame; scene %.2f ms), overlay + %s + "
                        "present %.2f ms (%s), input and the rest %.2f ms; %ux%u, %s, present path: %s)\n",
                        1000.0 / mean, mean, sorted[sorted.size() / 2], frameMs_.size(), renderMsSum_ / n, mapsMsSum_ / n,
                        double(mapBuildsSum_) / n, sceneMsSum_ / n, copyVerb, presentMsSum_ / n, presentSplit.c_str(),
                        std::max(0.0, mean - (renderMsSum_ + presentMsSum_) / n), extent.width, extent.height,
                        ctx_.deviceName().c_str(), presentPath.c_str());
        }
    }
    ViewerResult r;
    r.frames = frames_;
    r.validationMessages = ctx_.validationMessageCount();
    return r;
}

} // namespace obscura::view
