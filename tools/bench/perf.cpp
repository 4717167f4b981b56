// The performance suite (--perf) and the effect-cost table: frame time against
// the constant-colour floor and the OpenGL peer in the same run, sweeps over triangles and pixels,
// whole-process start-up cold and warm (child processes of obscura-render), peak memory, map build
// times, LP_NUM_THREADS 1 vs 2.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bench.h"
#include "render/maps/map_kind.h"
#include "scene/gltf_loader.h"

namespace obscura::bench {
namespace fs = std::filesystem;
namespace {

using scene::MapFormat;
using scene::TexgenMode;
using Clock = std::chrono::steady_clock;

bool isTexgenScene(const scene::Scene& s) {
    for (const auto& m : s.materials)
        if (m.texgen) return true;
    return false;
}

scene::Image patternImage(uint32_t size) {
    return scene::rgba8Image(size, size, [size](uint32_t x, uint32_t y) {
        const uint8_t v = ((x / 16 + y / 16) & 1) ? 230 : 40;
        return glm::u8vec4(v, uint8_t(255 - v / 2), uint8_t(x * 255 / size), 255);
    });
}

// The reference workload: a sphere with per-vertex sphere-map texgen and one linear
// texture sample per fragment (a 256 x 256 2D texture, level 0 only), unlit.
scene::Scene texgenSphere(int triangles) {
    scene::Material m;
    m.unlit = true;
    scene::TexgenExtension tg;
    tg.coords[0].mode = tg.coords[1].mode = TexgenMode::SphereMap;
    tg.source.kind = scene::TextureSourceKind::Texture2D;
    tg.source.texture = 0;
    tg.combine = scene::Combine::Replace;
    m.texgen = tg;
    const int slices = sphereSlicesForTriangles(triangles);
    scene::Scene s = singleMeshScene(scene::uvSphere(1.0f, slices, std::max(4, slices / 2)), m, {0, 0, 2.6f}, {0, 0, 0}, 0.9f);
    s.images.push_back(patternImage(256));
    s.samplers.push_back({9729, 9729, 10497, 10497});
    s.textures.push_back({0, 0});
    return s;
}

PlanOptions planOf(const Config& c) {
    PlanOptions po;
    po.lighting = c.lighting;
    return po;
}

struct FrameVsFloor {
    CaseResult frame, floor;
    Spread gl;
    std::string glNote;
};

FrameVsFloor frameAndFloor(const Config& c, VulkanContext& ctx, ShaderCompiler& compiler, const scene::Scene& s, uint32_t w,
                           uint32_t h, bool peer) {
    FrameVsFloor r;
    RenderOptions ro;
    ro.width = w;
    ro.height = h;
    MeasureOptions mo{false, c.warmup, c.runs};
    PlanOptions po;
    po.lighting = c.lighting;
    measure(ctx, compiler, s, po, ro, mo, r.frame);
    po.debug = DebugOutput::ConstantColor;
    measure(ctx, compiler, s, po, ro, mo, r.floor);
    if (peer && GlPeer::available() && (isTexgenScene(s) || c.lighting == LightingMode::Gl)) {
        const ViewSetup view = cameraView(s, -1, float(w) / float(h));
        r.gl = GlPeer::frameTimes(s, view, w, h, c.warmup, c.runs, r.glNote);
    }
    return r;
}

CaseResult perfRow(const std::string& technique, const std::string& name, const FrameVsFloor& f, nlohmann::json settings) {
    CaseResult r = f.frame;
    r.technique = technique;
    r.name = name;
    r.settings = std::move(settings);
    r.extra["floor_wall_ms"] = f.floor.frame.wallMs.median;
    r.extra["floor_device_ms"] = f.floor.frame.deviceMs.median;
    r.extra["floor_wall_iqr_ms"] = f.floor.frame.wallMs.iqr();
    r.extra["ratio_wall_to_floor"] = f.frame.frame.wallMs.median / f.floor.frame.wallMs.median;
    r.extra["ratio_scene_device_to_floor"] = f.frame.frame.sceneMs.median / f.floor.frame.sceneMs.median;
    if (f.gl.median > 0) {
        r.extra["gl_ms"] = f.gl.median;
        r.extra["gl_iqr_ms"] = f.gl.iqr();
        r.extra["ratio_to_gl"] = f.frame.frame.wallMs.median / f.gl.median;
        r.extra["gl_note"] = f.glNote;
    }
    return r;
}

void line(const CaseResult& r) {
    char b[400];
    const auto& e = r.extra;
    std::snprintf(b, sizeof b, "[perf] %-16s %-40s frame %.2f ms (iqr %.2f, dev %.2f)  floor %.2f  x%.2f%s", r.technique.c_str(),
                  r.name.c_str(), r.frame.wallMs.median, r.frame.wallMs.iqr(), r.frame.deviceMs.median,
                  e.value("floor_wall_ms", 0.0), e.value("ratio_wall_to_floor", 0.0),
                  e.contains("gl_ms") ? ("  GL " + std::to_string(e["gl_ms"].get<double>()).substr(0, 6) + " ms, Obscura/GL x" +
                                         std::to_string(e["ratio_to_gl"].get<double>()).substr(0, 4))
                                            .c_str()
                                      : "");
    progress(b);
}

} // namespace

// Runs argv with extra environment variables; stdout captured. Peak RSS comes from GNU time, which
// forks the program from its own small image: the rusage of a child forked from this bench would
// count the bench's pages (Linux keeps the high-water mark of the forked image across exec).
ChildResult runChild(std::vector<std::string> argv, const std::vector<std::pair<std::string, std::string>>& env) {
    ChildResult r;
    const fs::path outFile = fs::temp_directory_path() / ("obscura-bench-child-" + std::to_string(getpid()) + ".out");
    const fs::path rssFile = fs::temp_directory_path() / ("obscura-bench-child-" + std::to_string(getpid()) + ".rss");
    const bool gnuTime = fs::exists("/usr/bin/time");
    if (gnuTime) argv.insert(argv.begin(), {"/usr/bin/time", "-f", "%M", "-o", rssFile.string()});
    const auto start = Clock::now();
    const pid_t pid = fork();
    if (pid == 0) {
        for (const auto& [k, v] : env) setenv(k.c_str(), v.c_str(), 1);
        FILE* f = std::fopen(outFile.c_str(), "w");
        if (f) dup2(fileno(f), 1);
        std::vector<char*> args;
        for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
        args.push_back(nullptr);
        execv(args[0], args.data());
        _exit(127);
    }
    struct rusage ru {};
    int status = 0;
    wait4(pid, &status, 0, &ru);
    r.wallMs = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.maxRssMb = gnuTime ? 0.0 : double(ru.ru_maxrss) / 1024.0;
    if (gnuTime) {
        std::ifstream rss(rssFile);
        std::string l, last;
        while (std::getline(rss, l))
            if (!l.empty()) last = l; // "Command exited with non-zero status" may come first
        r.maxRssMb = std::atof(last.c_str()) / 1024.0;
        fs::remove(rssFile);
    }
    std::ifstream in(outFile);
    std::stringstream ss;
    ss << in.rdbuf();
    r.out = ss.str();
    fs::remove(outFile);
    return r;
}

void runPerfSuite(const Config& c, VulkanContext& ctx, ShaderCompiler& compiler, std::vector<CaseResult>& results,
                  nlohmann::json& perf) {
    // ---- every scene in scenes/ at 1024x1024: frame, floor, GL peer ----
    std::vector<fs::path> scenes;
    for (const auto& e : fs::directory_iterator(fs::path(c.sourceDir) / "scenes"))
        if (e.path().extension() == ".gltf") scenes.push_back(e.path());
    std::sort(scenes.begin(), scenes.end());
    for (const auto& path : scenes) {
        const std::string name = path.stem().string();
        if (!selected(c, "scenes", name)) continue;
        try {
            const scene::Scene s = scene::loadScene(path, {});
            const auto f = frameAndFloor(c, ctx, compiler, s, 1024, 1024, true);
            size_t tris = 0;
            for (const auto& inst : s.instances)
                for (const auto& p : s.meshes[size_t(inst.mesh)].primitives) tris += p.indices.size() / 3;
            CaseResult r = perfRow(
                "scenes", name, f,
                {{"scene", path.filename().string()}, {"resolution", 1024}, {"triangles", tris}, {"texgen", isTexgenScene(s)}});
            line(r);
            results.push_back(r);
        } catch (const std::exception& e) {
            progress("[perf] scenes " + name + " FAILED: " + e.what());
        }
    }

    // ---- mesh-density sweep at 1024x1024 and resolution sweep with 100k triangles ----
    const std::vector<int> tris =
        c.quick ? std::vector<int>{1000, 100000, 1000000} : std::vector<int>{1000, 10000, 100000, 300000, 1000000};
    for (int t : tris) {
        const std::string name = std::to_string(t) + " triangles 1024x1024";
        if (!selected(c, "triangles", name)) continue;
        const scene::Scene s = texgenSphere(t);
        const auto f = frameAndFloor(c, ctx, compiler, s, 1024, 1024, true);
        CaseResult r =
            perfRow("triangles", name, f, {{"triangles", s.meshes[0].primitives[0].indices.size() / 3}, {"resolution", 1024}});
        line(r);
        results.push_back(r);
    }
    const std::vector<uint32_t> sizes =
        c.quick ? std::vector<uint32_t>{256, 1024, 4096} : std::vector<uint32_t>{256, 512, 1024, 2048, 4096};
    for (uint32_t size : sizes) {
        const std::string name = "100k triangles " + std::to_string(size) + "x" + std::to_string(size);
        if (!selected(c, "pixels", name)) continue;
        const scene::Scene s = texgenSphere(100000);
        const auto f = frameAndFloor(c, ctx, compiler, s, size, size, true);
        CaseResult r = perfRow("pixels", name, f,
                               {{"triangles", s.meshes[0].primitives[0].indices.size() / 3},
                                {"resolution", size},
                                {"pixels", uint64_t(size) * size}});
        line(r);
        results.push_back(r);
    }

    // ---- map build times against size and samples (device time of steady rebuilds) ----
    {
        struct M {
            bool cube;
            int size, k;
            double floorMs;
        };
        std::vector<M> maps = {{false, 256, 1, 0}, {false, 1024, 1, 17}, {false, 1024, 4, 82},
                               {true, 128, 1, 0},  {true, 512, 1, 26},   {true, 512, 4, 108}};
        if (!c.quick) maps.insert(maps.end(), {{false, 2048, 1, 0}, {false, 512, 2, 0}, {true, 1024, 1, 0}, {true, 256, 2, 0}});
        for (const auto& m : maps) {
            const std::string name =
                std::string(m.cube ? "cube map 6x" : "sphere map ") + std::to_string(m.size) + " k=" + std::to_string(m.k);
            if (!selected(c, "maps", name)) continue;
            scene::Material mat;
            mat.unlit = true;
            scene::TexgenExtension tg;
            scene::sampleGeneratedMap(tg, m.cube ? scene::GeneratedMap::CubeMap : scene::GeneratedMap::SphereMap);
            mat.texgen = tg;
            scene::Scene s = singleMeshScene(scene::uvSphere(1, 64, 32), mat, {0, 0, 3}, {0, 0, 0}, 0.8f);
            scene::EnvironmentExtension env;
            env.request(m.cube ? scene::GeneratedMap::CubeMap : scene::GeneratedMap::SphereMap, m.size);
            env.samples = m.k;
            env.format = MapFormat::RGBA16F;
            s.environment = env;
            CaseResult r;
            r.technique = "maps";
            r.name = name;
            r.settings = {{"map", m.cube ? "cube" : "sphere"}, {"size", m.size}, {"samples_k", m.k}, {"format", "rgba16f"}};
            RenderOptions ro;
            ro.width = ro.height = 256;
            measure(ctx, compiler, s, planOf(c), ro, {true, 1, 3}, r);
            if (m.floorMs > 0) {
                r.extra["handwritten_floor_ms"] = m.floorMs;
                r.extra["ratio_to_floor"] = r.oneOff.mapBuildMs.median / m.floorMs;
            }
            char b[256];
            std::snprintf(b, sizeof b, "[perf] maps %-28s build %.2f ms (iqr %.2f)%s", name.c_str(), r.oneOff.mapBuildMs.median,
                          r.oneOff.mapBuildMs.iqr(),
                          m.floorMs > 0 ? (" vs hand-written " + std::to_string(int(m.floorMs)) + " ms").c_str() : "");
            progress(b);
            results.push_back(r);
        }
    }

    // ---- effect costs: one mesh, the plain material, then each effect on in turn ----
    if (selected(c, "effects", "effects")) {
        const scene::Primitive mesh = scene::uvSphere(1.0f, 224, 112); // ~50k triangles
        scene::Image height;
        height.width = height.height = 256;
        for (uint32_t y = 0; y < 256; ++y)
            for (uint32_t x = 0; x < 256; ++x) {
                const uint8_t v = uint8_t(127 + 120 * std::sin(x * 0.2) * std::sin(y * 0.2));
                height.rgba8.insert(height.rgba8.end(), {v, v, 255, 255});
            }
        struct Effect {
            std::string name;
            std::function<void(scene::Scene&, scene::Material&)> apply;
        };
        // A generated map of size 256, looked up by the texgen its kind gives (scene/generated_map.h).
        auto texgenGenerated = [](scene::Scene& s, scene::Material& m, scene::GeneratedMap map) {
            s.environment->request(map, 256);
            scene::TexgenExtension tg;
            scene::sampleGeneratedMap(tg, map);
            m.texgen = tg;
        };
        std::vector<Effect> effects = {
            {"plain (lit)", [](scene::Scene&, scene::Material&) {}},
            {"base colour texture",
             [](scene::Scene& s, scene::Material& m) {
                 m.baseColorTexture.texture = 0;
                 (void)s;
             }},
            {"sphere-map texgen (2D texture)",
             [](scene::Scene&, scene::Material& m) {
                 scene::TexgenExtension tg;
                 tg.coords[0].mode = tg.coords[1].mode = TexgenMode::SphereMap;
                 tg.source.texture = 0;
                 m.texgen = tg;
             }},
            {"sphere map (generated 256)",
             [&](scene::Scene& s, scene::Material& m) { texgenGenerated(s, m, scene::GeneratedMap::SphereMap); }},
            {"cube reflection (generated 256)",
             [&](scene::Scene& s, scene::Material& m) { texgenGenerated(s, m, scene::GeneratedMap::CubeMap); }},
            {"phong map (generated 256)",
             [&](scene::Scene& s, scene::Material& m) { texgenGenerated(s, m, scene::GeneratedMap::PhongMap); }},
            {"contour stripes (generated 256)",
             [&](scene::Scene& s, scene::Material& m) {
                 texgenGenerated(s, m, scene::GeneratedMap::ContourStripes);
                 m.texgen->coords[0].plane = {0, 8, 0, 0};
             }},
            {"bump (height 256)",
             [](scene::Scene&, scene::Material& m) {
                 m.bump = scene::BumpExtension{1, 0.02f};
             }},
            {"normal texture", [](scene::Scene&, scene::Material& m) { m.normalTexture.texture = 1; }},
            {"texture shading per vertex",
             [](scene::Scene&, scene::Material& m) {
                 scene::TextureShadingExtension t;
                 t.evaluate = scene::Evaluate::Vertex;
                 m.textureShading = t;
             }},
            {"texture shading per pixel",
             [](scene::Scene&, scene::Material& m) {
                 scene::TextureShadingExtension t;
                 t.evaluate = scene::Evaluate::Fragment;
                 m.textureShading = t;
             }},
            {"skin (Seeliger) per pixel",
             [](scene::Scene&, scene::Material& m) {
                 scene::TextureShadingExtension t;
                 t.model = scene::ShadingModel::Seeliger;
                 t.evaluate = scene::Evaluate::Fragment;
                 m.textureShading = t;
             }},
        };
        for (const auto& e : effects) {
            scene::Material m;
            m.baseColorFactor = {0.8f, 0.7f, 0.6f, 1};
            m.metallic = 0.0f;
            m.roughness = 0.5f;
            scene::Scene s = singleMeshScene(mesh, m, {0.6f, 0.8f, 2.8f}, {0, 0, 0}, 0.8f);
            s.images.push_back(patternImage(256));
            s.images.push_back(height);
            s.samplers.push_back({});
            s.textures.push_back({0, 0});
            s.textures.push_back({1, 0});
            s.environment = scene::EnvironmentExtension{};
            scene::Light light;
            light.direction = glm::normalize(glm::vec3(-0.4f, -0.6f, -0.7f));
            s.lights.push_back(light);
            e.apply(s, s.materials[0]);
            CaseResult r;
            r.technique = "effects";
            r.name = e.name;
            r.settings = {{"triangles", mesh.indices.size() / 3}, {"resolution", 1024}};
            RenderOptions ro;
            try {
                measure(ctx, compiler, s, planOf(c), ro, {false, c.warmup, c.runs}, r);
            } catch (const std::exception& ex) {
                progress("[effects] " + e.name + " FAILED: " + ex.what());
                continue;
            }
            r.extra["startup_ms"] = r.oneOff.compileMs + r.oneOff.pipelineMs + r.oneOff.firstFrameMs;
            char b[300];
            std::snprintf(
                b, sizeof b,
                "[effects] %-34s compile %.1f + pipelines %.1f + first frame (JIT, maps) %.1f ms; frame %.2f ms (iqr %.2f)",
                e.name.c_str(), r.oneOff.compileMs, r.oneOff.pipelineMs, r.oneOff.firstFrameMs, r.frame.wallMs.median,
                r.frame.wallMs.iqr());
            progress(b);
            results.push_back(r);
        }
    }

    // ---- whole-process start-up (obscura-render), cold and warm; peak RSS; GL process peer ----
    if (selected(c, "startup", "startup")) {
        const fs::path tmp = fs::temp_directory_path() / ("obscura-bench-" + std::to_string(getpid()));
        fs::create_directories(tmp);
        nlohmann::json startup = nlohmann::json::array();
        const std::vector<std::string> startupScenes = {"showcase.gltf", "texgen_sphere_map_chrome.gltf"};
        for (const auto& sceneName : startupScenes) {
            const std::string scenePath = (fs::path(c.sourceDir) / "scenes" / sceneName).string();
            for (const std::string mode : {"cold", "warm"}) {
                const int reps = c.quick ? 2 : 3;
                std::vector<double> wall, rss;
                nlohmann::json phases;
                const fs::path cache = tmp / ("cache-" + mode);
                if (mode == "warm") { // populate Mesa's and Obscura's caches once
                    runChild({c.renderPath, scenePath, "-o", (tmp / "warmup.png").string()},
                             {{"OBSCURA_CACHE_DIR", cache.string()}, {"MESA_SHADER_CACHE_DIR", (tmp / "mesa-warm").string()}});
                }
                for (int i = 0; i < reps; ++i) {
                    std::vector<std::pair<std::string, std::string>> env;
                    if (mode == "cold") {
                        fs::remove_all(cache);
                        env = {{"MESA_SHADER_CACHE_DISABLE", "true"}, {"OBSCURA_CACHE_DIR", cache.string()}};
                    } else {
                        env = {{"OBSCURA_CACHE_DIR", cache.string()}, {"MESA_SHADER_CACHE_DIR", (tmp / "mesa-warm").string()}};
                    }
                    const fs::path stats = tmp / "stats.json";
                    const ChildResult r =
                        runChild({c.renderPath, scenePath, "-o", (tmp / "out.png").string(), "--stats", stats.string()}, env);
                    if (r.status != 0) {
                        progress("[startup] " + sceneName + " " + mode + ": obscura-render exit " + std::to_string(r.status));
                        continue;
                    }
                    wall.push_back(r.wallMs);
                    rss.push_back(r.maxRssMb);
                    std::ifstream in(stats);
                    nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
                    if (!j.is_discarded()) phases = j["timings_ms"], phases["memory"] = j["memory"];
                }
                const Spread w = spreadOf(wall), m = spreadOf(rss);
                startup.push_back({{"scene", sceneName},
                                   {"mode", mode},
                                   {"wall_ms", w.median},
                                   {"wall_min_ms", w.min},
                                   {"wall_max_ms", w.max},
                                   {"peak_rss_mb", m.median},
                                   {"phases_ms_last_run", phases}});
                char b[300];
                std::snprintf(b, sizeof b, "[startup] %-32s %-4s whole process %.0f ms (min %.0f, max %.0f), peak RSS %.1f MB",
                              sceneName.c_str(), mode.c_str(), w.median, w.min, w.max, m.median);
                progress(b);
            }
            if (GlPeer::available() && sceneName != "showcase.gltf") {
                std::vector<double> wall, rss;
                for (int i = 0; i < (c.quick ? 2 : 3); ++i) {
                    const ChildResult r =
                        runChild({c.selfPath, "--gl-child", scenePath, "--gl-child-output", (tmp / "gl.png").string()}, {});
                    if (r.status != 0) continue;
                    wall.push_back(r.wallMs);
                    rss.push_back(r.maxRssMb);
                }
                const Spread w = spreadOf(wall), m = spreadOf(rss);
                startup.push_back({{"scene", sceneName},
                                   {"mode", "gl-osmesa"},
                                   {"wall_ms", w.median},
                                   {"wall_min_ms", w.min},
                                   {"wall_max_ms", w.max},
                                   {"peak_rss_mb", m.median}});
                char b[300];
                std::snprintf(b, sizeof b, "[startup] %-32s GL (OSMesa) whole process %.0f ms, peak RSS %.1f MB",
                              sceneName.c_str(), w.median, m.median);
                progress(b);
            }
        }
        perf["startup"] = startup;
        fs::remove_all(tmp);
    }

    // ---- LP_NUM_THREADS 1 vs 2 (child processes of this bench) ----
    if (selected(c, "threads", "threads")) {
        nlohmann::json threads = nlohmann::json::array();
        for (const std::string sceneName : {"showcase.gltf", "texgen_sphere_map_chrome.gltf"}) {
            const std::string scenePath = (fs::path(c.sourceDir) / "scenes" / sceneName).string();
            nlohmann::json row{{"scene", sceneName}};
            for (const std::string n : {"1", "2"}) {
                const ChildResult r = runChild({c.selfPath, "--frame-child", scenePath}, {{"LP_NUM_THREADS", n}});
                nlohmann::json j = nlohmann::json::parse(r.out, nullptr, false);
                if (r.status != 0 || j.is_discarded()) continue;
                row["threads_" + n] = j;
            }
            if (row.contains("threads_1") && row.contains("threads_2"))
                row["speedup_wall"] = row["threads_1"]["wall_ms"].get<double>() / row["threads_2"]["wall_ms"].get<double>();
            char b[300];
            std::snprintf(b, sizeof b, "[threads] %-32s LP_NUM_THREADS=1 %.2f ms, =2 %.2f ms", sceneName.c_str(),
                          row.contains("threads_1") ? row["threads_1"]["wall_ms"].get<double>() : 0.0,
                          row.contains("threads_2") ? row["threads_2"]["wall_ms"].get<double>() : 0.0);
            progress(b);
            threads.push_back(row);
        }
        perf["lp_num_threads"] = threads;
    }

    runGoalsSuite(c, ctx, compiler, results, perf);
}

int runFrameChild(const std::string& scenePath, uint32_t size) {
    const scene::Scene s = scene::loadScene(scenePath, {});
    VulkanContext ctx(ContextOptions{});
    ShaderCompiler compiler;
    RenderOptions ro;
    ro.width = ro.height = size;
    CaseResult r;
    measure(ctx, compiler, s, {}, ro, {false, 2, 9}, r);
    std::printf("{\"wall_ms\": %.4f, \"wall_iqr_ms\": %.4f, \"device_ms\": %.4f}\n", r.frame.wallMs.median, r.frame.wallMs.iqr(),
                r.frame.deviceMs.median);
    return 0;
}

} // namespace obscura::bench
