#pragma once
// The machine-readable result of a run (--results FILE.json), which
// `obscura-render merge-reports` reads back from several shards:
//   {"format": "obscura-render results 1", "suite": NAME, "shard": "K/N" or null, "device": NAME,
//    "tolerance": SPEC, "seconds": S, "interruptedBy": "SIGINT" or null,
//    "tests": [{"name", "status" (outcome.h statusName), "message", "warning", "written", "scene",
//               "expected", "output", "diff", "tolerance", "labels", "skip", "knownFailure",
//               "seconds"}, ...]}
// Paths are relative to the results file's folder (absolute when they are on another file
// system root), so a CI artifact holding the file and the images can be moved whole.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "outcome.h"
#include "reports.h"

namespace obscura::render_tool {

struct RunResults {
    ReportContext context; // suite name, device, run-wide tolerance, seconds, summary
    std::string toleranceSpec;
    std::string shard;
    std::string interruptedBy;
    std::vector<JobOutcome> outcomes;
};

nlohmann::json resultsJson(const RunResults& results, const std::filesystem::path& resultsFile);
// Throws InputError naming the file and what is wrong with it.
RunResults readResults(const std::filesystem::path& resultsFile);

} // namespace obscura::render_tool
