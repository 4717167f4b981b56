#pragma once
// What a run renders: SCENE -o OUT [--expect EXPECTED] pairs, the lines of --list and the
// tests of a --suite folder (suite.h), in that order.
#include <string>
#include <vector>

#include "options.h"

namespace obscura::render_tool {

struct Job {
    std::string scene;
    std::string output;
    std::string expected;     // empty: render only
    std::string name;         // what the reports call it
    std::string refused;      // set when the job's own line is unusable: the message (bad input)
    SceneSettings settings;   // the command line's, with a suite manifest's applied
    std::string skip;         // a suite test marked skip: the reason (not rendered)
    std::string knownFailure; // a suite test marked as a known failure: the reason
    std::vector<std::string> labels;
};

// A --list line is "SCENE OUT.png [EXPECTED.png]" ('#' starts a comment line); relative paths
// are taken from the list's folder, OUT from --out-dir when given. A bad list line becomes a
// refused job, so the rest still run; an unreadable list or suite throws InputError.
std::vector<Job> collectJobs(const Arguments& args);

// OUT.png -> OUT.diff.png
std::string diffPathFor(const std::string& output);

} // namespace obscura::render_tool
