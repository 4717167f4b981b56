// The speed goals, each measured in this run as a ratio against its peer (Mesa's GL fixed
// function through OSMesa, stb_image_write, the same scene unlit) or its floor (the minimal
// programs of floors.cpp, the goal's own budget):
//   whole process to PNG (obscura-render vs the GL child), phases against their floors, PNG
//   encoding, peak RSS, steady frames (per-vertex and per-pixel lighting), lit vs unlit, viewer fps under
//   Xvfb, batch of scenes/ in one process.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

#include <stb_image_write.h>

#include "bench.h"
#include "goals.h"
#include "image/image_io.h"
#include "scene/gltf_loader.h"

namespace obscura::bench {
namespace fs = std::filesystem;

double least(const std::vector<double>& v) { return v.empty() ? 0 : *std::min_element(v.begin(), v.end()); }

nlohmann::json toJson(const Goal& g) {
    nlohmann::json j{{"goal", g.id},
                     {"what", g.what},
                     {"peer", g.peer},
                     {"measured", g.measured},
                     {"reference", g.reference},
                     {"ratio", g.ratio},
                     {"target_ratio", g.target},
                     {"measured_ok", g.measuredOk},
                     {"note", g.note}};
    j["met"] = g.measuredOk && g.ratio <= g.target;
    return j;
}

void report(const Goal& g) {
    char b[400];
    std::snprintf(b, sizeof b, "[goals] %-28s %-44s %9.2f / %9.2f = x%.2f (target <= %.2f) %s%s%s", g.id.c_str(), g.what.c_str(),
                  g.measured, g.reference, g.ratio, g.target,
                  !g.measuredOk         ? "NOT MEASURED"
                  : g.ratio <= g.target ? "met"
                                        : "not met",
                  g.note.empty() ? "" : ": ", g.note.c_str());
    progress(b);
}

Goal ratioGoal(std::string id, std::string what, std::string peer, double measured, double reference, double target,
               std::string note) {
    Goal g{std::move(id), std::move(what), std::move(peer)};
    g.measured = measured;
    g.reference = reference;
    g.target = target;
    g.measuredOk = measured > 0 && reference > 0;
    g.ratio = g.measuredOk ? measured / reference : 0;
    g.note = std::move(note);
    return g;
}

namespace {

using Clock = std::chrono::steady_clock;

// A floor program's figures: the least wall and CPU ms of `runs` child processes.
struct Floor {
    double wallMs = 0, cpuMs = 0, pngMs = 0;
};
Floor floorOf(const Config& c, const std::string& phase, uint64_t arg, int runs,
              const std::vector<std::pair<std::string, std::string>>& env, const std::string& framePng = {}) {
    std::vector<double> wall, cpu, png;
    for (int i = 0; i < runs; ++i) {
        std::vector<std::string> argv = {c.floorPath, phase, std::to_string(arg)};
        if (!framePng.empty()) argv.push_back(framePng);
        const ChildResult r = runChild(argv, env);
        const nlohmann::json j = nlohmann::json::parse(r.out, nullptr, false);
        if (r.status != 0 || j.is_discarded()) {
            progress("[goals] floor " + phase + " failed (exit " + std::to_string(r.status) + ")");
            continue;
        }
        wall.push_back(j["wall_ms"].get<double>());
        cpu.push_back(j["cpu_ms"].get<double>());
        if (j.contains("png_encode_ms")) png.push_back(j["png_encode_ms"].get<double>());
    }
    return {least(wall), least(cpu), least(png)};
}

// The scene whose phases are held against their floors: one lit pipeline and a 350 KB texture.
const std::string kPhaseScene = "texgen_projective.gltf";

} // namespace

void runGoalsSuite(const Config& c, VulkanContext& ctx, ShaderCompiler& compiler, const std::vector<CaseResult>&,
                   nlohmann::json& perf) {
    // --only frames: the steady-frame goals alone (frame_goals.cpp).
    const bool framesOnly = !selected(c, "goals", "goals");
    if (framesOnly && !selected(c, "goals", "frames")) return;
    std::vector<Goal> goals;
    nlohmann::json detail = nlohmann::json::object();
    const fs::path tmp = fs::temp_directory_path() / ("obscura-bench-goals-" + std::to_string(getpid()));
    fs::create_directories(tmp);
    // Warm caches of this run's own (Mesa's shader cache, Obscura's SPIR-V cache).
    const std::vector<std::pair<std::string, std::string>> warmEnv = {{"OBSCURA_CACHE_DIR", (tmp / "obscura-cache").string()},
                                                                      {"MESA_SHADER_CACHE_DIR", (tmp / "mesa-cache").string()}};
    const int reps = c.quick ? 3 : 5;
    const std::string scenesDir = (fs::path(c.sourceDir) / "scenes").string();

    // ---- whole process, 1024x1024 to PNG, legacy colour, warm: obscura-render against the GL child ----
    std::vector<std::string> texgenScenes;
    for (const auto& e : fs::directory_iterator(scenesDir))
        if (e.path().extension() == ".gltf" && e.path().stem().string().rfind("texgen_", 0) == 0)
            texgenScenes.push_back(e.path().filename().string());
    std::sort(texgenScenes.begin(), texgenScenes.end());
    const auto publish = [&] {
        nlohmann::json out = nlohmann::json::array();
        for (const auto& g : goals) out.push_back(toJson(g));
        perf["goals"] = out;
        perf["goals_detail"] = detail;
        fs::remove_all(tmp);
    };
    if (framesOnly) {
        runFrameGoals(c, ctx, compiler, texgenScenes, detail, goals);
        publish();
        return;
    }
    nlohmann::json process = nlohmann::json::array();
    nlohmann::json phaseStats;
    // Each scene's frame keeps its own file: the readback floor encodes the phase scene's.
    auto framePng = [&](const std::string& sceneName) { return (tmp / (fs::path(sceneName).stem().string() + ".png")).string(); };
    auto renderProcess = [&](const std::string& sceneName, std::vector<double>& wall, std::vector<double>& rss,
                             nlohmann::json* phases) {
        const fs::path stats = tmp / "stats.json";
        const ChildResult r = runChild({c.renderPath, scenesDir + "/" + sceneName, "-o", framePng(sceneName), "--color", "legacy",
                                        "--stats", stats.string()},
                                       warmEnv);
        if (r.status != 0) return;
        wall.push_back(r.wallMs);
        rss.push_back(r.maxRssMb);
        if (phases) {
            // Each phase's least over the runs, as for the whole process (one run's phases are noisy).
            std::ifstream in(stats);
            nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
            if (j.is_discarded()) return;
            if (phases->is_object() && phases->contains("timings_ms"))
                for (auto& [k, v] : j["timings_ms"].items())
                    if (v.is_number() && (*phases)["timings_ms"].contains(k))
                        v = std::min(v.get<double>(), (*phases)["timings_ms"][k].get<double>());
            *phases = std::move(j);
        }
    };
    double worstProcess = 0, worstRss = 0;
    std::string worstProcessScene, worstRssScene;
    bool processMeasured = !texgenScenes.empty() && GlPeer::available();
    for (const auto& sceneName : texgenScenes) {
        std::vector<double> wall, rss, glWall, glRss;
        renderProcess(sceneName, wall, rss, nullptr); // warms the caches
        wall.clear();
        rss.clear();
        for (int i = 0; i < reps; ++i) {
            renderProcess(sceneName, wall, rss, sceneName == kPhaseScene ? &phaseStats : nullptr);
            if (!GlPeer::available()) continue;
            const ChildResult g = runChild(
                {c.selfPath, "--gl-child", scenesDir + "/" + sceneName, "--gl-child-output", (tmp / "gl.png").string()}, {});
            if (g.status == 0) glWall.push_back(g.wallMs), glRss.push_back(g.maxRssMb);
        }
        const double w = least(wall), gw = least(glWall), m = least(rss), gm = least(glRss);
        process.push_back({{"scene", sceneName}, {"obscura_ms", w}, {"gl_ms", gw}, {"obscura_rss_mb", m}, {"gl_rss_mb", gm}});
        char b[300];
        std::snprintf(b, sizeof b, "[goals] whole process %-36s Obscura %.0f ms (%.1f MB), GL %.0f ms (%.1f MB)",
                      sceneName.c_str(), w, m, gw, gm);
        progress(b);
        if (w <= 0 || gw <= 0)
            processMeasured = false;
        else if (w / gw > worstProcess)
            worstProcess = w / gw, worstProcessScene = sceneName;
        if (m > 0 && gm > 0 && m / gm > worstRss) worstRss = m / gm, worstRssScene = sceneName;
    }
    detail["whole_process"] = process;
    // The GL child given the allocator set-up every Obscura program makes first
    // (engine/util/heap_reuse), through glibc's tunables: what of the whole-process ratio is the
    // allocator, which any program could adopt, and what is the renderer.
    const std::string sameHeapTunables = "glibc.malloc.hugetlb=1:glibc.malloc.mmap_threshold=33554432:"
                                         "glibc.malloc.trim_threshold=1073741824";
    std::vector<double> glSameHeap;
    double obscuraPhaseSceneMs = 0;
    if (GlPeer::available()) {
        for (int i = 0; i < reps; ++i) {
            const ChildResult g = runChild(
                {c.selfPath, "--gl-child", scenesDir + "/" + kPhaseScene, "--gl-child-output", (tmp / "gl.png").string()},
                {{"GLIBC_TUNABLES", sameHeapTunables}});
            if (g.status == 0) glSameHeap.push_back(g.wallMs);
        }
        for (const auto& row : process)
            if (row["scene"] == kPhaseScene) obscuraPhaseSceneMs = row["obscura_ms"].get<double>();
    }
    {
        Goal g;
        g.id = "whole-process";
        g.what = "worst texgen scene, Obscura / GL, 1024x1024 PNG";
        g.peer = "GL child (OSMesa: load, draw, read back, the same libspng PNG)";
        g.measuredOk = processMeasured;
        g.ratio = worstProcess;
        g.measured = worstProcess;
        g.reference = 1;
        g.target = 0.6;
        g.note = "worst: " + worstProcessScene;
        goals.push_back(g);
        report(g);
        Goal r = g;
        r.id = "peak-rss";
        r.what = "worst texgen scene, Obscura / GL peak RSS";
        r.peer = "GL child (GNU time %M)";
        r.ratio = r.measured = worstRss;
        r.measuredOk = worstRss > 0;
        r.target = 1.0;
        r.note = "worst: " + worstRssScene;
        goals.push_back(r);
        report(r);
    }
    {
        const std::string scene = " (" + kPhaseScene.substr(0, kPhaseScene.size() - 5) + ")";
        const Goal g = ratioGoal("whole-process-same-heap", "Obscura / GL child with Obscura's allocator set-up" + scene,
                                 "GL child, GLIBC_TUNABLES " + sameHeapTunables, obscuraPhaseSceneMs, least(glSameHeap), 0.6,
                                 "not a goal of its own: the allocator's part of whole-process");
        goals.push_back(g);
        report(g);
    }
    {
        std::vector<double> wall, rss;
        renderProcess("showcase.gltf", wall, rss, nullptr);
        wall.clear();
        for (int i = 0; i < reps; ++i) renderProcess("showcase.gltf", wall, rss, nullptr);
        const Goal g = ratioGoal("showcase-process", "showcase whole process ms / 250 ms", "budget", least(wall), 250, 1.0);
        goals.push_back(g);
        report(g);
    }

    // ---- phases of obscura-render (kPhaseScene, last warm run) against their floors ----
    if (phaseStats.is_object() && phaseStats.contains("timings_ms")) {
        const auto& t = phaseStats["timings_ms"];
        const uint64_t textureBytes = phaseStats["memory"].value("texture_bytes", uint64_t(0));
        const Floor init = floorOf(c, "init", 0, reps, warmEnv);
        const Floor upload = floorOf(c, "upload", std::max<uint64_t>(textureBytes, 4), reps, warmEnv);
        const Floor uploadMips = floorOf(c, "upload-mips", std::max<uint64_t>(textureBytes, 4), reps, warmEnv);
        floorOf(c, "draw", 0, 1, warmEnv); // warms Mesa's cache for the floor's own shaders
        const Floor draw = floorOf(c, "draw", 0, reps, warmEnv);
        const Floor readback = floorOf(c, "readback", 0, reps, warmEnv, framePng(kPhaseScene));
        size_t pipelines = phaseStats["pipelines"].size();
        for (const auto& p : phaseStats["passes"])
            if (p.value("kind", std::string()) == "compute") ++pipelines;
        detail["phase_floors"] = {
            {"scene", kPhaseScene},
            {"phases_ms", t},
            {"pipelines_first_drawn", pipelines},
            {"floor_init", {{"wall_ms", init.wallMs}, {"cpu_ms", init.cpuMs}}},
            {"floor_upload", {{"wall_ms", upload.wallMs}, {"cpu_ms", upload.cpuMs}, {"bytes", textureBytes}}},
            {"floor_upload_mips", {{"wall_ms", uploadMips.wallMs}, {"cpu_ms", uploadMips.cpuMs}}},
            {"floor_draw", {{"wall_ms", draw.wallMs}, {"cpu_ms", draw.cpuMs}}},
            {"floor_readback", {{"wall_ms", readback.wallMs}, {"cpu_ms", readback.cpuMs}, {"png_ms", readback.pngMs}}}};
        const std::string scene = " (" + kPhaseScene.substr(0, kPhaseScene.size() - 5) + ")";
        for (const Goal& g : {
                 ratioGoal("phase-init", "init" + scene, "instance + device program", t.value("init", 0.0), init.wallMs, 1.5),
                 ratioGoal("phase-upload", "upload" + scene + ", " + std::to_string(textureBytes) + " B textures",
                           "copy of the same bytes", t.value("upload", 0.0), upload.wallMs, 1.5,
                           "with mips by blit the floor program takes " + std::to_string(int(uploadMips.wallMs)) + " ms"),
                 ratioGoal("phase-first-frame", "setup + first frame" + scene,
                           std::to_string(pipelines) + " x one pipeline's first draw",
                           t.value("setup", 0.0) + t.value("render", 0.0), double(pipelines) * draw.wallMs, 1.5,
                           "includes the map builds"),
                 ratioGoal("phase-readback", "readback + PNG" + scene, "copy-out + libspng of the same frame",
                           t.value("readback", 0.0), readback.wallMs + readback.pngMs, 1.5),
             }) {
            goals.push_back(g);
            report(g);
        }
        // What goal 1 asks of the whole process, held against the floors alone: the least any
        // Vulkan program on lavapipe spends on this scene's work (instance and device, one
        // pipeline's first draw, copy-out and PNG), without process start or scene loading.
        double glProcessMs = 0;
        for (const auto& row : process)
            if (row["scene"] == kPhaseScene) glProcessMs = row["gl_ms"].get<double>();
        const Goal floorSum =
            ratioGoal("whole-process-floor", "floors alone: init + one first draw + readback + PNG / GL process" + scene,
                      "GL child", init.wallMs + draw.wallMs + readback.wallMs + readback.pngMs, glProcessMs, 0.6,
                      "a bound, not Obscura: where it is above the target, no program on this stack meets whole-process");
        goals.push_back(floorSum);
        report(floorSum);
    }

    // ---- PNG encoding of a rendered 1024x1024 frame: libspng against 25 ms and against stb ----
    {
        const scene::Scene s = scene::loadScene(scenesDir + "/showcase.gltf", {});
        RenderOptions ro;
        ro.width = ro.height = 1024;
        const RenderPlan plan = buildRenderPlan(s, PlanOptions{});
        SceneResources resources(ctx, compiler, s, plan);
        FrameRenderer renderer(resources, ro);
        renderer.renderFrame();
        const Rgba8Image frame = renderer.readRgba8();
        std::vector<double> spng, stb;
        size_t spngBytes = 0;
        int stbBytes = 0;
        for (int i = 0; i < reps + 2; ++i) {
            const auto t = Clock::now();
            spngBytes = encodePng(frame).size();
            spng.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t).count());
        }
        for (int i = 0; i < 3; ++i) {
            const auto t = Clock::now();
            std::vector<uint8_t> png;
            stbi_write_png_to_func(
                [](void* context, void* data, int size) {
                    auto* out = static_cast<std::vector<uint8_t>*>(context);
                    out->insert(out->end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + size);
                },
                &png, int(frame.width), int(frame.height), 4, frame.pixels.data(), int(frame.width * 4));
            stbBytes = int(png.size());
            stb.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t).count());
        }
        detail["png"] = {
            {"libspng_ms", least(spng)}, {"libspng_bytes", spngBytes}, {"stb_ms", least(stb)}, {"stb_bytes", stbBytes}};
        for (const Goal& g : {ratioGoal("png-encode", "libspng, showcase frame 1024x1024 / 25 ms", "budget", least(spng), 25, 1.0,
                                        std::to_string(spngBytes) + " B"),
                              ratioGoal("png-vs-stb", "libspng / stb_image_write, same frame", "stb_image_write", least(spng),
                                        least(stb), 1.0, "stb " + std::to_string(stbBytes) + " B")}) {
            goals.push_back(g);
            report(g);
        }
    }

    // ---- steady frames: against GL, per pixel against gl mode, draw order, fixed cost (frame_goals.cpp) ----
    runFrameGoals(c, ctx, compiler, texgenScenes, detail, goals);

    // ---- viewer under Xvfb, showcase at 1280x720, still and orbiting ----
    {
        const std::string viewer = (fs::path(c.renderPath).parent_path() / "obscura-view").string();
        const bool canRun = fs::exists(viewer) && fs::exists("/usr/bin/xvfb-run");
        nlohmann::json view = nlohmann::json::object();
        for (const std::string mode : {"still", "orbiting"}) {
            double fps = 0;
            std::string split;
            if (canRun) {
                std::vector<std::string> argv = {"/usr/bin/xvfb-run",
                                                 "-a",
                                                 "-s",
                                                 "-screen 0 1280x720x24",
                                                 viewer,
                                                 scenesDir + "/showcase.gltf",
                                                 "--width",
                                                 "1280",
                                                 "--height",
                                                 "720",
                                                 "--frames",
                                                 c.quick ? "60" : "120",
                                                 "--print-fps",
                                                 "--present",
                                                 "immediate"};
                if (mode == "orbiting") argv.insert(argv.end(), {"--spin", "1.5"});
                const ChildResult r = runChild(argv, warmEnv);
                std::smatch m;
                if (r.status == 0 && std::regex_search(r.out, m, std::regex("fps ([0-9.]+) \\((.*)\\)"))) {
                    fps = std::stod(m[1]);
                    split = m[2];
                } else {
                    split = "obscura-view exit " + std::to_string(r.status);
                }
            }
            view[mode] = {{"fps", fps}, {"detail", split}};
            const double target = mode == "still" ? 30 : 24;
            // The goal is a minimum: the ratio is target / measured, met at <= 1.
            Goal g = ratioGoal("viewer-" + mode, "showcase 1280x720 Xvfb, " + std::to_string(int(target)) + " fps / measured fps",
                               "target frame rate", target, fps, 1.0, canRun ? split : "obscura-view or xvfb-run missing");
            g.measured = fps;
            g.reference = target;
            goals.push_back(g);
            report(g);
        }
        detail["viewer"] = view;
    }

    // ---- batch: the scenes of scenes/ at 512x512 in one process ----
    {
        const fs::path list = tmp / "batch.txt";
        {
            std::ofstream out(list);
            for (const auto& e : fs::directory_iterator(scenesDir))
                if (e.path().extension() == ".gltf")
                    out << fs::absolute(e.path()).string() << " " << (tmp / (e.path().stem().string() + ".png")).string() << "\n";
        }
        size_t scenes = 0;
        {
            std::ifstream in(list);
            std::string l;
            while (std::getline(in, l)) scenes += !l.empty();
        }
        std::vector<double> wall;
        nlohmann::json phaseSums = nlohmann::json::object();
        for (int i = 0; i < (c.quick ? 3 : 4); ++i) {
            const fs::path stats = tmp / "batch.json";
            const ChildResult r = runChild(
                {c.renderPath, "--list", list.string(), "--width", "512", "--height", "512", "--stats", stats.string()}, warmEnv);
            if (r.status != 0) {
                progress("[goals] batch: obscura-render exit " + std::to_string(r.status));
                continue;
            }
            if (i == 0) continue; // warms the caches
            wall.push_back(r.wallMs);
            std::ifstream in(stats);
            const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
            if (j.is_discarded()) continue;
            nlohmann::json sums = {{"init", j["timings_ms"].value("init", 0.0)}};
            for (const auto& job : j["jobs"])
                for (const auto& [k, v] : job["timings_ms"].items())
                    if (v.is_number() && k != "total" && k.rfind("steady", 0) != 0)
                        sums[k] = sums.value(k, 0.0) + v.get<double>();
            phaseSums = sums;
        }
        std::string dominant;
        double most = 0;
        for (const auto& [k, v] : phaseSums.items())
            if (v.get<double>() > most && k != "compile") most = v.get<double>(), dominant = k;
        detail["batch"] = {{"scenes", scenes}, {"wall_ms", least(wall)}, {"phase_sums_ms_last_run", phaseSums}};
        const Goal g =
            ratioGoal("batch", std::to_string(scenes) + " scenes 512x512, one process / 1000 ms", "budget", least(wall), 1000,
                      1.0, dominant.empty() ? "" : "largest phase: " + dominant + " " + std::to_string(int(most)) + " ms");
        goals.push_back(g);
        report(g);
    }

    publish();
}

} // namespace obscura::bench
