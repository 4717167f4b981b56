#pragma once
// A speed goal of obscura-bench --perf: a ratio measured in this run against a peer (Mesa's GL,
// stb_image_write, the same scene unlit) or a floor (floors.cpp, a minimal program), and its
// target. goals.cpp measures most; frame_goals.cpp the steady frames.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench.h"

namespace obscura::bench {

struct Goal {
    std::string id, what, peer;
    double measured = 0, reference = 0, ratio = 0, target = 0;
    bool measuredOk = false;
    std::string note;
};

nlohmann::json toJson(const Goal& g);
void report(const Goal& g); // one progress line: measured / reference = ratio, met or not
Goal ratioGoal(std::string id, std::string what, std::string peer, double measured, double reference, double target,
               std::string note = {});

// The least-disturbed run: on cores shared with other work the minimum of a few runs estimates a
// program's own cost better than the median (other processes only ever add time).
double least(const std::vector<double>& v);

// The steady-frame goals (frame_goals.cpp): the texgen scenes against GL like for like and per
// pixel against gl mode; what the draw order and culling buy on a scene made to show them and on
// the showcase; the frame's fixed cost against an empty frame's floor; varyings per variant.
void runFrameGoals(const Config& c, VulkanContext& ctx, ShaderCompiler& compiler, const std::vector<std::string>& texgenScenes,
                   nlohmann::json& detail, std::vector<Goal>& goals);

} // namespace obscura::bench
