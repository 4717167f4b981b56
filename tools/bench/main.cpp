// obscura-bench: what accuracy costs in time and performance against the floor and
// OpenGL's fixed function (--perf). Writes DIR/results.json, results.csv, report.md
// and one SVG per technique.
//   obscura-bench [--out DIR] [--quick] [--perf] [--only NAME]
#include <sys/resource.h>
#include <sys/utsname.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "bench.h"
#include "util/error.h"
#include "util/formatted.h"
#include "util/heap_reuse.h"
#include "util/version.h"
#include "vk/context.h"

namespace fs = std::filesystem;
using namespace obscura;
using namespace obscura::bench;

namespace {

std::string fmt(double v, int digits = 3) { return formatted("%.*f", digits, v); }
std::string sci(double v) { return formatted("%.2e", v); }

std::string loadAverage() {
    std::ifstream in("/proc/loadavg");
    std::string a, b, c;
    in >> a >> b >> c;
    return a + " " + b + " " + c;
}

std::string cpuModel() {
    std::ifstream in("/proc/cpuinfo");
    std::string l;
    while (std::getline(in, l))
        if (l.rfind("model name", 0) == 0) return l.substr(l.find(':') + 2);
    return "unknown CPU";
}

// Time a setting costs per frame: the steady frame (device) plus, for map-building techniques, one
// rebuild of its maps (a sphere map is rebuilt whenever the camera turns).
double costMs(const CaseResult& r) { return r.frame.deviceMs.median + r.oneOff.mapBuildMs.median; }

void writeCsv(const fs::path& path, const std::vector<CaseResult>& results) {
    std::ofstream o(path);
    o << "technique,name,rmse,max_error,share_over_1_255,share_over_3_255,pixels,frame_wall_ms,frame_wall_iqr_ms,"
         "frame_device_ms,scene_pass_device_ms,map_build_ms,map_build_iqr_ms,compile_ms,pipeline_ms,first_frame_ms,"
         "floor_wall_ms,ratio_to_floor,gl_ms,ratio_to_gl\n";
    for (const auto& r : results) {
        auto x = [&](const char* k) { return r.extra.contains(k) ? fmt(r.extra[k].get<double>(), 4) : std::string(); };
        o << r.technique << ",\"" << r.name << "\"," << (r.hasError ? sci(r.error.rmse) : "") << ","
          << (r.hasError ? sci(r.error.maxError) : "") << "," << (r.hasError ? fmt(r.error.over1, 5) : "") << ","
          << (r.hasError ? fmt(r.error.over3, 5) : "") << "," << (r.hasError ? std::to_string(r.error.pixels) : "") << ","
          << fmt(r.frame.wallMs.median, 4) << "," << fmt(r.frame.wallMs.iqr(), 4) << "," << fmt(r.frame.deviceMs.median, 4) << ","
          << fmt(r.frame.sceneMs.median, 4) << "," << fmt(r.oneOff.mapBuildMs.median, 4) << ","
          << fmt(r.oneOff.mapBuildMs.iqr(), 4) << "," << fmt(r.oneOff.compileMs, 3) << "," << fmt(r.oneOff.pipelineMs, 3) << ","
          << fmt(r.oneOff.firstFrameMs, 3) << "," << x("floor_wall_ms") << "," << x("ratio_wall_to_floor") << "," << x("gl_ms")
          << "," << x("ratio_to_gl") << "\n";
    }
}

const char* kAccuracyTechniques[] = {"environment", "texture_shading", "stripes", "bump", "msaa", "image_based_light"};

std::string accuracyTable(const std::vector<CaseResult>& results, const std::string& technique) {
    std::string t = "| setting | RMSE | max | >1/255 | >3/255 | frame ms (IQR) | device ms | map build ms (IQR) | compile + "
                    "pipeline ms | first frame ms |\n"
                    "|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& r : results) {
        if (r.technique != technique) continue;
        if (!r.hasError) {
            t += "| " + r.name + " | failed: " + r.extra.value("failed", std::string("?")) + " |||||||||\n";
            continue;
        }
        t += "| " + r.name + " | " + sci(r.error.rmse) + " | " + fmt(r.error.maxError, 4) + " | " + fmt(100 * r.error.over1, 2) +
             "% | " + fmt(100 * r.error.over3, 2) + "% | " + fmt(r.frame.wallMs.median, 2) + " (" + fmt(r.frame.wallMs.iqr(), 2) +
             ") | " + fmt(r.frame.deviceMs.median, 2) + " | " +
             (r.oneOff.mapBuildMs.max > 0 ? fmt(r.oneOff.mapBuildMs.median, 2) + " (" + fmt(r.oneOff.mapBuildMs.iqr(), 2) + ")"
                                          : "-") +
             " | " + fmt(r.oneOff.compileMs + r.oneOff.pipelineMs, 1) + " | " + fmt(r.oneOff.firstFrameMs, 1) + " |\n";
    }
    return t;
}

std::string perfTable(const std::vector<CaseResult>& results, const std::string& technique) {
    std::string t = "| case | frame wall ms (IQR) | device ms | floor ms (IQR) | frame/floor | GL ms (IQR) | Obscura/GL |\n"
                    "|---|---|---|---|---|---|---|\n";
    for (const auto& r : results) {
        if (r.technique != technique) continue;
        const auto& e = r.extra;
        t += "| " + r.name + " | " + fmt(r.frame.wallMs.median, 2) + " (" + fmt(r.frame.wallMs.iqr(), 2) + ") | " +
             fmt(r.frame.deviceMs.median, 2) + " | " + fmt(e.value("floor_wall_ms", 0.0), 2) + " (" +
             fmt(e.value("floor_wall_iqr_ms", 0.0), 2) + ") | " + fmt(e.value("ratio_wall_to_floor", 0.0), 2) + " | " +
             (e.contains("gl_ms") ? fmt(e["gl_ms"].get<double>(), 2) + " (" + fmt(e["gl_iqr_ms"].get<double>(), 2) + ")" : "-") +
             " | " + (e.contains("ratio_to_gl") ? fmt(e["ratio_to_gl"].get<double>(), 2) : "-") + " |\n";
    }
    return t;
}

void writeReport(const Config& c, const fs::path& dir, const nlohmann::json& machine, const std::vector<CaseResult>& results,
                 const nlohmann::json& perf, double totalS) {
    std::ofstream o(dir / "report.md");
    o << "# obscura-bench report\n\n";
    o << "- Date: " << machine["date"].get<std::string>() << "; machine: " << machine["cpu"].get<std::string>() << ", "
      << machine["cores"].get<int>() << " cores; device: " << machine["device"].get<std::string>()
      << "; load average (1, 5, 15 min) " << machine["load_average_start"].get<std::string>() << " at the start, "
      << machine["load_average_end"].get<std::string>()
      << " at the end (above 2 the cores were shared with other work and times are inflated)\n";
    o << "- Run: " << (c.quick ? "--quick" : "full") << (perf.is_null() ? "" : " --perf")
      << (c.only.empty() ? "" : " --only " + c.only) << " --lighting " << toString(c.lighting) << ", " << c.warmup
      << " warm-up frames, " << c.runs << " timed frames a case (median; IQR = interquartile range), " << fmt(totalS, 0)
      << " s in all. Times are milliseconds.\n";
    o << "- Error: against a per-pixel double-precision reference on the CPU from the exact geometry (ray against the analytic "
         "sphere or plane). Colours compare in display space (clamped to [0,1], sRGB-encoded, as the 8-bit PNG holds them); "
         "bump normals raw (N/2 + 1/2). RMSE over R, G, B of the compared pixels; >k/255: share of pixels with a channel off "
         "by more than k/255.\n";
    o << "- Time: frame = renderFrame wall time (record, submit, wait); device = sum of the frame's passes from timestamp "
         "queries; map build = steady rebuild of the technique's maps (device), the cost a view change adds. The plots' x axis "
         "is device frame + map build.\n\n";
    const std::map<std::string, std::string> about = {
        {"environment", "Mirror sphere (65k triangles, per-vertex texgen as in GL) reflecting the analytic sky; sphere map "
                        "(SPHERE_MAP texgen) vs cube map (REFLECTION_MAP), map size, supersamples k x k per texel, texel format. "
                        "Pixels fully inside the sphere."},
        {"texture_shading", "Phong texture shading on spheres of several densities, s,t per vertex (Gouraud) or per pixel, "
                            "against per-pixel Phong on the analytic sphere; table size and texel format."},
        {"stripes", "Contouring: ground plane with s = z (OBJECT_LINEAR), stripe texture N x 1 (1/4 black), with and without "
                    "mipmaps, against exactly box-filtered stripes (8 x 8 rays a pixel)."},
        {"bump", "Blinn bump mapping on a quad, height h = 1/2 + 1/2 sin(6 pi u) sin(6 pi v): forward vs central differences "
                 "(BUMP_DIFFERENCES), height-map size and texel format, against the normal from the exact derivatives "
                 "(DebugOutput::EyeNormal)."},
        {"msaa", "Image resolution and MSAA: silhouette pixels (partly covered) of the cube-mapped mirror sphere against an "
                 "8 x 8 box-filtered reference."},
        {"image_based_light",
         "The pbr mode's image-based light: four spheres (dielectric and metal, roughness 0.3 and 0.8) lit by "
         "the analytic sky alone, against glTF's BRDF integrated over the sky in double precision "
         "(tools/cpu_reference/pbr_reference.h), linear values, every 4th (quick: 8th) pixel; each "
         "knob of OBSCURA_environment.imageBasedLight varied from the defaults (map build = the four "
         "maps); 'split sum exact' is the approximation with its integrals exact, the floor no map "
         "setting can pass; the fragment and gl rows time the same spheres in those modes."}};
    for (const char* t : kAccuracyTechniques) {
        bool any = false;
        for (const auto& r : results) any |= r.technique == t;
        if (!any) continue;
        o << "## " << t << "\n\n"
          << about.at(t) << "\n\n![" << t << "](" << t << ".svg)\n\n"
          << accuracyTable(results, t) << "\n";
    }
    if (!perf.is_null()) {
        o << "## Performance (--perf)\n\nFloor: the same geometry and target drawn by one trivial constant-colour pipeline "
             "(DebugOutput::ConstantColor), in the same run. GL: Mesa's fixed-function pipeline through OSMesa (llvmpipe), same "
             "scene, camera and size, glClear + draws + glFinish (texgen scenes only).\n\n";
        for (const char* t : {"scenes", "triangles", "pixels"}) {
            o << "### " << t << "\n\n";
            if (std::string(t) != "scenes") o << "![" << t << "](" << t << ".svg)\n\n";
            o << perfTable(results, t) << "\n";
        }
        o << "### map builds (device ms, steady rebuilds)\n\n| map | build ms (IQR) | hand-written floor ms | ratio "
             "|\n|---|---|---|---|\n";
        for (const auto& r : results)
            if (r.technique == "maps")
                o << "| " << r.name << " | " << fmt(r.oneOff.mapBuildMs.median, 2) << " (" << fmt(r.oneOff.mapBuildMs.iqr(), 2)
                  << ") | "
                  << (r.extra.contains("handwritten_floor_ms") ? fmt(r.extra["handwritten_floor_ms"].get<double>(), 0) : "-")
                  << " | " << (r.extra.contains("ratio_to_floor") ? fmt(r.extra["ratio_to_floor"].get<double>(), 2) : "-")
                  << " |\n";
        o << "\n### effects on one mesh\n\nA 50k-triangle sphere at 1024x1024, one directional light; compile = glslang "
             "(0 when Obscura's SPIR-V cache has the variant), first frame = lavapipe's JIT of the pipelines + map builds + the "
             "frame; startup = the three.\n\n| material | compile ms | pipeline ms | first frame ms | "
             "startup ms | frame ms (IQR) | pipelines | device bytes besides target and textures (maps, tables, buffers) "
             "|\n|---|---|---|---|---|---|---|---|\n";
        for (const auto& r : results)
            if (r.technique == "effects")
                o << "| " << r.name << " | " << fmt(r.oneOff.compileMs, 1) << " | " << fmt(r.oneOff.pipelineMs, 1) << " | "
                  << fmt(r.oneOff.firstFrameMs, 1) << " | " << fmt(r.extra.value("startup_ms", 0.0), 1) << " | "
                  << fmt(r.frame.wallMs.median, 2) << " (" << fmt(r.frame.wallMs.iqr(), 2) << ") | "
                  << r.extra.value("pipelines", 0) << " | "
                  << (r.extra["memory"].value("device_allocated_bytes", int64_t(0)) -
                      r.extra["memory"].value("target_bytes", int64_t(0)) - r.extra["memory"].value("texture_bytes", int64_t(0)))
                  << " |\n";
        if (perf.contains("startup")) {
            o << "\n### whole-process start-up (child processes, 1024x1024, PNG written)\n\n| scene | mode | wall ms median "
                 "(min..max) | "
                 "peak RSS MB | phases of the last run (ms) |\n|---|---|---|---|---|\n";
            for (const auto& s : perf["startup"]) {
                std::string phases;
                if (s.contains("phases_ms_last_run") && s["phases_ms_last_run"].is_object())
                    for (const auto& [k, v] : s["phases_ms_last_run"].items())
                        if (v.is_number()) phases += k + " " + fmt(v.get<double>(), 0) + ", ";
                o << "| " << s["scene"].get<std::string>() << " | " << s["mode"].get<std::string>() << " | "
                  << fmt(s["wall_ms"].get<double>(), 0) << " (" << fmt(s["wall_min_ms"].get<double>(), 0) << ".."
                  << fmt(s["wall_max_ms"].get<double>(), 0) << ") | " << fmt(s["peak_rss_mb"].get<double>(), 1) << " | " << phases
                  << " |\n";
            }
        }
        if (perf.contains("goals")) {
            o << "\n### speed goals (each a ratio measured in this run; met when the ratio is at most the target)\n\n"
                 "| goal | what | measured | peer or floor | reference | ratio | target | status | note |\n"
                 "|---|---|---|---|---|---|---|---|---|\n";
            for (const auto& g : perf["goals"])
                o << "| " << g["goal"].get<std::string>() << " | " << g["what"].get<std::string>() << " | "
                  << fmt(g["measured"].get<double>(), 2) << " | " << g["peer"].get<std::string>() << " | "
                  << fmt(g["reference"].get<double>(), 2) << " | " << fmt(g["ratio"].get<double>(), 2) << " | "
                  << fmt(g["target_ratio"].get<double>(), 2) << " | "
                  << (!g["measured_ok"].get<bool>() ? "not measured"
                      : g["met"].get<bool>()        ? "met"
                                                    : "**not met**")
                  << " | " << g["note"].get<std::string>() << " |\n";
        }
        if (perf.contains("lp_num_threads")) {
            o << "\n### LP_NUM_THREADS (child processes, 1024x1024)\n\n| scene | 1 thread ms | 2 threads ms | speed-up "
                 "|\n|---|---|---|---|\n";
            for (const auto& s : perf["lp_num_threads"])
                o << "| " << s["scene"].get<std::string>() << " | "
                  << (s.contains("threads_1") ? fmt(s["threads_1"]["wall_ms"].get<double>(), 2) : "-") << " | "
                  << (s.contains("threads_2") ? fmt(s["threads_2"]["wall_ms"].get<double>(), 2) : "-") << " | "
                  << (s.contains("speedup_wall") ? fmt(s["speedup_wall"].get<double>(), 2) : "-") << " |\n";
        }
    }
}

void writePlots(const fs::path& dir, const std::vector<CaseResult>& results, bool perf) {
    for (const char* t : kAccuracyTechniques) {
        std::vector<PlotPoint> pts;
        for (const auto& r : results)
            if (r.technique == t && r.hasError) pts.push_back({costMs(r), std::max(r.error.rmse, 1e-7), r.name});
        if (pts.empty()) continue;
        std::ofstream(dir / (std::string(t) + ".svg"))
            << svgPlot(std::string(t) + ": error against time", "device ms a frame (+ map rebuild), log", "RMSE", pts, true);
    }
    if (!perf) return;
    for (const char* t : {"triangles", "pixels"}) {
        Series frame{"Obscura frame", "#36c", {}}, floor{"floor (constant colour)", "#888", {}},
            gl{"GL fixed function", "#d33", {}};
        for (const auto& r : results) {
            if (r.technique != t) continue;
            const double x =
                std::string(t) == "triangles" ? r.settings["triangles"].get<double>() : r.settings["pixels"].get<double>();
            frame.points.push_back({x, r.frame.wallMs.median, r.name});
            floor.points.push_back({x, r.extra.value("floor_wall_ms", 0.0), r.name});
            if (r.extra.contains("gl_ms")) gl.points.push_back({x, r.extra["gl_ms"].get<double>(), r.name});
        }
        if (frame.points.empty()) continue;
        std::vector<Series> series{frame, floor};
        if (!gl.points.empty()) series.push_back(gl);
        std::ofstream(dir / (std::string(t) + ".svg")) << svgSeries(std::string("frame time against ") + t, t, "ms", series);
    }
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"obscura-bench: accuracy against time for every technique; --perf: performance against the floor and GL"};
    app.set_version_flag(
        "--version", [] { return obscura::versionText("obscura-bench", obscura::VulkanContext::describeDefaultDevice()); },
        "print the version, the git revision and the Vulkan device and driver it would use, and exit");
    Config c;
    c.outDir = "bench-out";
    bool perf = false;
    std::string frameChild, glChild, glChildOutput;
    app.add_option("--out", c.outDir, "output folder");
    app.add_flag("--quick", c.quick, "the short suite (under 3 minutes on 2 cores)");
    app.add_flag("--perf", perf, "also the performance suite");
    app.add_option("--only", c.only, "run only cases whose technique or name contains this");
    std::string lighting = "fragment";
    app.add_option("--lighting", lighting, "perf suite: lighting of plain glTF materials, fragment or gl (per vertex, as GL)")
        ->check(CLI::IsMember({"fragment", "gl"}));
    app.add_option("--frame-child", frameChild, "internal: time one scene's frames, JSON to stdout")->group("");
    app.add_option("--gl-child", glChild, "internal: render one scene with GL (OSMesa) once")->group("");
    app.add_option("--gl-child-output", glChildOutput, "internal: the GL child's PNG")->group("");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 2;
    }
    try {
        c.lighting = *lightingModeFromString(lighting);
        if (!frameChild.empty()) return runFrameChild(frameChild, 1024);
        // The GL child is the peer as a GL program runs: glibc's allocator defaults. Everything
        // else in this process (Obscura's cases, and the GL frames timed beside them) keeps its
        // freed memory as obscura-render does.
        if (!glChild.empty()) return runGlChild(glChild, 1024, glChildOutput);
        configureHeapForFewPageFaults();

        const auto start = std::chrono::steady_clock::now();
        c.selfPath = fs::canonical("/proc/self/exe").string();
        c.renderPath = (fs::path(c.selfPath).parent_path() / "obscura-render").string();
        c.floorPath = (fs::path(c.selfPath).parent_path() / "obscura-bench-floor").string();
        c.sourceDir = OBSCURA_SOURCE_DIR;
        if (c.quick) c.runs = 5;
        fs::create_directories(c.outDir);

        VulkanContext ctx(ContextOptions{});
        ShaderCompiler compiler;
        nlohmann::json machine;
        {
            const std::time_t now = std::time(nullptr);
            char date[64];
            std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
            utsname u{};
            uname(&u);
            machine = {{"date", date},
                       {"cpu", cpuModel()},
                       {"cores", int(sysconf(_SC_NPROCESSORS_ONLN))},
                       {"device", ctx.deviceName()},
                       {"kernel", std::string(u.release)},
                       {"load_average_start", loadAverage()},
                       {"lp_num_threads", std::getenv("LP_NUM_THREADS") ? std::getenv("LP_NUM_THREADS") : "default"}};
        }
        progress("obscura-bench on " + ctx.deviceName() + " (" + machine["cpu"].get<std::string>() + ", " +
                 std::to_string(machine["cores"].get<int>()) + " cores)" + (c.quick ? ", quick" : "") + (perf ? ", perf" : ""));

        std::vector<CaseResult> results;
        runAccuracySuite(c, ctx, compiler, results);
        nlohmann::json perfJson;
        if (perf) {
            perfJson = nlohmann::json::object();
            runPerfSuite(c, ctx, compiler, results, perfJson);
        }
        const double totalS = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        machine["load_average_end"] = loadAverage();

        rusage ru{};
        getrusage(RUSAGE_SELF, &ru);
        nlohmann::json out{
            {"machine", machine},
            {"config", {{"quick", c.quick}, {"perf", perf}, {"only", c.only}, {"warmup", c.warmup}, {"runs", c.runs}}},
            {"total_s", totalS},
            {"bench_peak_rss_mb", double(ru.ru_maxrss) / 1024.0},
            {"results", nlohmann::json::array()}};
        for (const auto& r : results) out["results"].push_back(toJson(r));
        if (perf) out["perf"] = perfJson;
        const fs::path dir(c.outDir);
        std::ofstream(dir / "results.json") << out.dump(1) << "\n";
        writeCsv(dir / "results.csv", results);
        writeReport(c, dir, machine, results, perfJson, totalS);
        writePlots(dir, results, perf);
        progress("obscura-bench: " + std::to_string(results.size()) + " cases in " + fmt(totalS, 1) + " s; wrote " +
                 (dir / "report.md").string());
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "obscura-bench: error: %s\n", e.what());
        return 3;
    }
}
