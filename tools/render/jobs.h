#pragma once
// What a run renders: SCENE -o OUT [--expect EXPECTED] pairs, the lines of --list and the
// scenes of a --suite folder, in that order.
#include <string>
#include <vector>

#include "options.h"

namespace obscura::render_tool {

struct Job {
    std::string scene;
    std::string output;
    std::string expected; // empty: render only
    std::string name;     // what the reports call it
    std::string refused;  // set when the job's own line is unusable: the message (bad input)
};

// A --list line is "SCENE OUT.png [EXPECTED.png]" ('#' starts a comment line); relative paths
// are taken from the list's folder, OUT from --out-dir when given. A --suite folder gives
// every NAME.gltf / NAME.glb in it, expected image NAME.expected.png beside it, output
// OUT_DIR/NAME.png. A bad list line becomes a refused job, so the rest still run; an
// unreadable list or folder throws InputError.
std::vector<Job> collectJobs(const Arguments& args);

// OUT.png -> OUT.diff.png
std::string diffPathFor(const std::string& output);

} // namespace obscura::render_tool
