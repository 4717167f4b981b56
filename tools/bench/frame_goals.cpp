// The steady-frame goals of obscura-bench --perf, each a ratio measured in this run:
//   steady-frame            texgen scenes, Obscura (--lighting gl --color legacy) / GL drawing the same scene
//   steady-frame-overdraw   a scene made to show what the draw order and culling buy, against GL
//   fragment-vs-gl-mode     the per-pixel lit frame / the same scene lit per vertex (gl mode)
//   frame-fixed-cost        a frame with nothing in view / the floor: clear + submit + wait on the same target
//   lit-vs-unlit            per-pixel lit / every material unlit
// and rows without a goal: each draw-order measure on and off (the made scene and the showcase),
// and the varyings of every mesh variant of scenes/ (what the vertex stage hands the fragment stage).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include <glm/gtc/matrix_transform.hpp>

#include "goals.h"
#include "scene/gltf_loader.h"
#include "vk/commands.h"
#include "vk/resources.h"

namespace obscura::bench {
namespace fs = std::filesystem;
namespace {

using Clock = std::chrono::steady_clock;

struct Worst {
    double ratio = 0;
    std::string scene;
    void note(double r, const std::string& name) {
        if (r > ratio) ratio = r, scene = name;
    }
};

Goal worstGoal(const char* id, const std::string& what, const char* peer, const Worst& w, double target,
               const std::string& note) {
    Goal g;
    g.id = id;
    g.what = what;
    g.peer = peer;
    g.measuredOk = w.ratio > 0;
    g.ratio = g.measured = w.ratio;
    g.reference = 1;
    g.target = target;
    g.note = "worst: " + w.scene + note;
    return g;
}

scene::Scene withAllUnlit(scene::Scene s) {
    for (auto& m : s.materials) m.unlit = true;
    return s;
}

bool hasLitMaterial(const scene::Scene& s) {
    return std::any_of(s.materials.begin(), s.materials.end(), [](const scene::Material& m) { return !m.unlit; });
}

PlanOptions legacy(LightingMode lighting) {
    PlanOptions o;
    o.color = ColorMode::Legacy; // as the GL peer: no sRGB, no environment background
    o.lighting = lighting;
    return o;
}

// Obscura's least steady frame (ms) of `s`.
double frameMs(const Config& c, VulkanContext& ctx, ShaderCompiler& compiler, const scene::Scene& s, const PlanOptions& plan,
               const RenderOptions& render) {
    CaseResult r;
    measure(ctx, compiler, s, plan, render, {false, c.warmup, c.runs}, r);
    return r.frame.wallMs.min;
}

RenderOptions square1024(DrawOrdering ordering = {}) {
    RenderOptions ro;
    ro.width = ro.height = 1024;
    ro.drawOrdering = ordering;
    return ro;
}

// ---- texgen scenes: like for like against GL, per pixel against gl mode, lit against unlit ----
void texgenSceneGoals(const Config& c, VulkanContext& ctx, ShaderCompiler& compiler, const std::vector<std::string>& texgenScenes,
                      nlohmann::json& detail, std::vector<Goal>& goals) {
    const std::string scenesDir = (fs::path(c.sourceDir) / "scenes").string();
    Worst likeForLike, perPixel, litUnlit;
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& sceneName : texgenScenes) {
        const std::string name = fs::path(sceneName).stem().string();
        double f = 0, g = 0, u = 0;
        Spread gl;
        std::string glNote;
        scene::Scene s;
        try {
            s = scene::loadScene(scenesDir + "/" + sceneName, {});
            f = frameMs(c, ctx, compiler, s, legacy(LightingMode::Fragment), square1024());
            g = frameMs(c, ctx, compiler, s, legacy(LightingMode::Gl), square1024());
            u = frameMs(c, ctx, compiler, withAllUnlit(s), legacy(LightingMode::Fragment), square1024());
            if (GlPeer::available()) gl = GlPeer::frameTimes(s, cameraView(s, -1, 1.0f), 1024, 1024, c.warmup, c.runs, glNote);
        } catch (const std::exception& ex) {
            progress("[goals] frames " + name + " FAILED: " + ex.what());
            continue;
        }
        const bool lit = hasLitMaterial(s);
        rows.push_back({{"scene", name},
                        {"lit", lit},
                        {"fragment_lighting_ms", f},
                        {"gl_lighting_ms", g},
                        {"unlit_ms", u},
                        {"gl_ms", gl.min},
                        {"gl_note", glNote}});
        char b[400];
        std::snprintf(b, sizeof b, "[goals] frames %-32s per-pixel %.2f ms, --lighting gl %.2f ms, unlit %.2f ms, GL %.2f ms",
                      name.c_str(), f, g, u, gl.min);
        progress(b);
        if (gl.min > 0) likeForLike.note(g / gl.min, name);
        if (lit && g > 0) perPixel.note(f / g, name);
        if (lit && u > 0) litUnlit.note(f / u, name);
    }
    detail["frames"] = rows;
    const std::string n = std::to_string(rows.size());
    for (const Goal& goal :
         {worstGoal("steady-frame", "worst of " + n + " texgen scenes, frame Obscura --lighting gl --color legacy / GL",
                    "GL frame (glClear + draws + glFinish)", likeForLike, 1.0, ""),
          worstGoal("fragment-vs-gl-mode", "worst lit texgen scene, per-pixel lit / the same lit per vertex (--lighting gl)",
                    "Obscura --lighting gl", perPixel, 1.2, ""),
          worstGoal("lit-vs-unlit", "worst lit texgen scene, per-pixel lit / unlit frame", "same scene, every material unlit",
                    litUnlit, 1.5, "")}) {
        goals.push_back(goal);
        report(goal);
    }
}

// A scene made to show what the draw order and culling buy: 12 lit chrome spheres (sphere-map
// texgen on a 2D texture, about 9k triangles each) one behind the other on the view axis, in the
// file from the farthest to the nearest (the order a GL program drawing the file shades every
// one of them in), and 12 more behind the camera, outside the view.
scene::Scene overdrawScene() {
    scene::Material m;
    m.baseColorFactor = {0.9f, 0.9f, 0.9f, 1};
    scene::TexgenExtension tg;
    tg.coords[0].mode = tg.coords[1].mode = scene::TexgenMode::SphereMap;
    tg.source.kind = scene::TextureSourceKind::Texture2D;
    tg.source.texture = 0;
    tg.combine = scene::Combine::Modulate;
    m.texgen = tg;
    scene::Scene s = singleMeshScene(scene::uvSphere(1.0f, 96, 48), m, {0, 0, 0}, {0, 0, -1}, 0.9f);
    s.images.push_back(scene::rgba8Image(256, 256, [](uint32_t x, uint32_t y) {
        const uint8_t v = ((x / 16 + y / 16) & 1) ? 230 : 60;
        return glm::u8vec4(v, 200, uint8_t(x), 255);
    }));
    s.samplers.push_back({9729, 9987, 10497, 10497});
    s.textures.push_back({0, 0});
    scene::Light light;
    light.direction = glm::normalize(glm::vec3(-0.3f, -0.5f, -0.8f));
    s.lights.push_back(light);
    s.instances.clear();
    for (int i = 0; i < 12; ++i) // far to near: z = -30 ... -3.5
        s.instances.push_back(
            {0, i, glm::translate(glm::mat4(1.0f), glm::vec3(0.15f * float(i % 3), 0.0f, -30.0f + 2.4f * float(i)))});
    for (int i = 0; i < 12; ++i) // behind the eye
        s.instances.push_back({0, 12 + i, glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, 4.0f + 2.5f * float(i)))});
    s.boundsMin = glm::vec3(-1.5f, -1.0f, -31.0f);
    s.boundsMax = glm::vec3(1.5f, 1.0f, 32.0f);
    return s;
}

struct OrderingCase {
    const char* name;
    DrawOrdering ordering;
};
const OrderingCase kOrderings[] = {
    {"all on (default)", {}},
    {"front to back off", {.frontToBack = false}},
    {"culling off", {.cullOutsideView = false}},
    {"by pipeline", {.byPipeline = true}},
    {"all off (the file's order, everything drawn)", {.frontToBack = false, .cullOutsideView = false}},
};

// ---- each draw-order measure on and off, on the made scene (and GL) and on the showcase ----
void drawOrderGoals(const Config& c, VulkanContext& ctx, ShaderCompiler& compiler, nlohmann::json& detail,
                    std::vector<Goal>& goals) {
    nlohmann::json rows = nlohmann::json::array();
    const scene::Scene made = overdrawScene();
    const scene::Scene showcase = scene::loadScene(fs::path(c.sourceDir) / "scenes" / "showcase.gltf", {});
    double madeDefault = 0;
    for (const auto& [sceneName, s, plan] :
         {std::tuple<const char*, const scene::Scene&, PlanOptions>{"overdraw (made)", made, legacy(LightingMode::Gl)},
          std::tuple<const char*, const scene::Scene&, PlanOptions>{"showcase", showcase, PlanOptions{}}}) {
        for (const auto& o : kOrderings) {
            double ms = 0;
            try {
                ms = frameMs(c, ctx, compiler, s, plan, square1024(o.ordering));
            } catch (const std::exception& ex) {
                progress(std::string("[goals] draw order ") + sceneName + " FAILED: " + ex.what());
                continue;
            }
            if (&o == &kOrderings[0] && &s == &made) madeDefault = ms;
            rows.push_back({{"scene", sceneName}, {"ordering", o.name}, {"frame_ms", ms}});
            char b[300];
            std::snprintf(b, sizeof b, "[goals] draw order %-18s %-46s frame %.2f ms", sceneName, o.name, ms);
            progress(b);
        }
    }
    std::string glNote;
    const Spread gl = GlPeer::available()
                          ? GlPeer::frameTimes(made, cameraView(made, -1, 1.0f), 1024, 1024, c.warmup, c.runs, glNote)
                          : Spread{};
    rows.push_back(
        {{"scene", "overdraw (made)"}, {"ordering", "GL (the file's order)"}, {"frame_ms", gl.min}, {"gl_note", glNote}});
    char b[200];
    std::snprintf(b, sizeof b, "[goals] draw order %-18s %-46s frame %.2f ms", "overdraw (made)", "GL (the file's order)",
                  gl.min);
    progress(b);
    detail["draw_order"] = rows;
    const Goal g = ratioGoal("steady-frame-overdraw", "made scene (12 overlapping spheres far to near, 12 behind the eye) / GL",
                             "GL frame, the file's order", madeDefault, gl.min, 0.8);
    goals.push_back(g);
    report(g);
}

// The floor of a frame's fixed cost: clear the colour and depth targets, submit, wait.
double emptyFrameFloorMs(const Config& c, VulkanContext& ctx) {
    CommandRunner runner(ctx);
    ImageDesc colorDesc;
    colorDesc.width = colorDesc.height = 1024;
    colorDesc.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    Image color = createImage(ctx, colorDesc);
    ImageDesc depthDesc = colorDesc;
    depthDesc.format = VK_FORMAT_D32_SFLOAT;
    depthDesc.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
    Image depth = createImage(ctx, depthDesc);
    std::vector<double> times;
    for (int i = 0; i < c.warmup + c.runs; ++i) {
        const auto start = Clock::now();
        runner.run([&](VkCommandBuffer cmd) {
            const VkPipelineStageFlags2 all = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
            const VkAccessFlags2 any = VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;
            transitionImage(cmd, color,
                            {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, all, all, any, any});
            transitionImage(cmd, depth,
                            {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, all, all, any, any});
            VkRenderingAttachmentInfo ca{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
            ca.imageView = color.view;
            ca.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
            ca.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
            ca.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
            VkRenderingAttachmentInfo da{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
            da.imageView = depth.view;
            da.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
            da.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
            da.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
            da.clearValue.depthStencil = {1.0f, 0};
            VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
            ri.renderArea = {{0, 0}, {1024, 1024}};
            ri.layerCount = 1;
            ri.colorAttachmentCount = 1;
            ri.pColorAttachments = &ca;
            ri.pDepthAttachment = &da;
            vkCmdBeginRendering(cmd, &ri);
            vkCmdEndRendering(cmd);
        });
        if (i >= c.warmup) times.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    }
    return least(times);
}

// ---- the frame's fixed cost: a frame with nothing in view against the floor ----
void fixedCostGoal(const Config& c, VulkanContext& ctx, ShaderCompiler& compiler, nlohmann::json& detail,
                   std::vector<Goal>& goals) {
    scene::Scene s = overdrawScene();
    s.instances.erase(s.instances.begin(), s.instances.begin() + 12); // only the ones behind the eye: every draw culled
    const double obscura = frameMs(c, ctx, compiler, s, legacy(LightingMode::Gl), square1024());
    const double floor = emptyFrameFloorMs(c, ctx);
    detail["fixed_cost"] = {{"obscura_empty_frame_ms", obscura}, {"floor_ms", floor}};
    const Goal g = ratioGoal("frame-fixed-cost", "a frame with nothing in view, 1024x1024 / the floor", "clear + submit + wait",
                             obscura, floor, 1.2, "record, frame uniforms, map checks, barriers, submit, fence wait");
    goals.push_back(g);
    report(g);
}

// ---- what each mesh variant of scenes/ hands from its vertex to its fragment stage ----
void varyingsRows(const Config& c, ShaderCompiler& compiler, nlohmann::json& detail) {
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& e : fs::directory_iterator(fs::path(c.sourceDir) / "scenes")) {
        if (e.path().extension() != ".gltf") continue;
        const scene::Scene s = scene::loadScene(e.path(), {});
        for (LightingMode mode : {LightingMode::Fragment, LightingMode::Gl}) {
            const RenderPlan plan = buildRenderPlan(s, legacy(mode));
            for (const auto& p : plan.pipelines) {
                const StageInterface vs = compiler.reflectInterface(ShaderStage::Vertex, "mesh.vert", p.defines);
                int flat = 0;
                for (const auto& v : vs.outputs) flat += v.flat ? v.components : 0;
                rows.push_back({{"scene", e.path().stem().string()},
                                {"lighting", toString(mode)},
                                {"variant", p.name},
                                {"outputs", vs.outputs.size()},
                                {"components", vs.outputComponents()},
                                {"flat_components", flat}});
                char b[400];
                std::snprintf(b, sizeof b, "[goals] varyings %-30s %-8s %2zu outputs, %3d floats (%3d flat): %s",
                              e.path().stem().string().c_str(), toString(mode), vs.outputs.size(), vs.outputComponents(), flat,
                              p.name.c_str());
                progress(b);
            }
        }
    }
    detail["varyings"] = rows;
}

} // namespace

void runFrameGoals(const Config& c, VulkanContext& ctx, ShaderCompiler& compiler, const std::vector<std::string>& texgenScenes,
                   nlohmann::json& detail, std::vector<Goal>& goals) {
    texgenSceneGoals(c, ctx, compiler, texgenScenes, detail, goals);
    drawOrderGoals(c, ctx, compiler, detail, goals);
    fixedCostGoal(c, ctx, compiler, detail, goals);
    varyingsRows(c, compiler, detail);
}

} // namespace obscura::bench
