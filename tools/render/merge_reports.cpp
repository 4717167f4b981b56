#include "merge_reports.h"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <map>

#include <CLI/CLI.hpp>

#include "image/image_compare.h"
#include "options.h"
#include "report_files.h"
#include "results.h"
#include "util/error.h"

namespace obscura::render_tool {

namespace {

struct MergeArguments {
    std::vector<std::string> inputs;
    ReportFiles outputs;
    std::string suiteName;
};

// The tests of every file, each once, sorted by name.
std::vector<JobOutcome> mergedOutcomes(const std::vector<RunResults>& runs, const std::vector<std::string>& files) {
    std::map<std::string, std::string> seenIn;
    std::vector<JobOutcome> outcomes;
    for (size_t i = 0; i < runs.size(); ++i)
        for (const JobOutcome& o : runs[i].outcomes) {
            const auto [where, added] = seenIn.emplace(o.job.name, files[i]);
            if (!added)
                throw InputError("test " + o.job.name + " is in both " + where->second + " and " + files[i] +
                                 " (are they shards of one --shard N?)");
            outcomes.push_back(o);
        }
    std::stable_sort(outcomes.begin(), outcomes.end(),
                     [](const JobOutcome& a, const JobOutcome& b) { return a.job.name < b.job.name; });
    return outcomes;
}

RunResults merge(const MergeArguments& args) {
    std::vector<RunResults> runs;
    for (const auto& file : args.inputs) runs.push_back(readResults(file));
    RunResults merged;
    merged.context = runs[0].context;
    merged.toleranceSpec = runs[0].toleranceSpec;
    merged.context.tolerance = parseTolerance(merged.toleranceSpec);
    merged.context.seconds = 0;
    for (size_t i = 0; i < runs.size(); ++i) {
        if (args.suiteName.empty() && runs[i].context.suiteName != merged.context.suiteName)
            throw InputError(args.inputs[i] + " holds the suite \"" + runs[i].context.suiteName + "\", " + args.inputs[0] +
                             " the suite \"" + merged.context.suiteName + "\" (--suite-name merges them as one)");
        // A shard that ran no test started no device.
        const std::string& device = runs[i].context.device;
        if (merged.context.device.empty())
            merged.context.device = device;
        else if (!device.empty() && merged.context.device.find(device) == std::string::npos)
            merged.context.device += ", " + device;
        if (merged.interruptedBy.empty()) merged.interruptedBy = runs[i].interruptedBy;
        merged.context.seconds += runs[i].context.seconds;
    }
    if (!args.suiteName.empty()) merged.context.suiteName = args.suiteName;
    merged.outcomes = mergedOutcomes(runs, args.inputs);
    merged.context.summary = summaryLine(merged.outcomes, worstExitCode(merged.outcomes), merged.interruptedBy);
    return merged;
}

} // namespace

int mergeReports(int argc, char** argv) {
    CLI::App app{"obscura-render merge-reports: one JUnit file, HTML report and results file from the --results files of "
                 "a suite's shards"};
    MergeArguments args;
    app.add_option("results", args.inputs, "the shards' --results files")->required()->check(CLI::ExistingFile);
    app.add_option("--junit", args.outputs.junit, "write the merged JUnit XML report");
    app.add_option("--html", args.outputs.html, "write the merged HTML report (a page, or a folder for FOLDER/index.html)");
    app.add_option("--results", args.outputs.results, "write the merged results file");
    app.add_option("--suite-name", args.suiteName, "the suite's name in the reports (default: the results files')");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? kSuccess : kUsage;
    }
    try {
        const RunResults merged = merge(args);
        int exitCode = worstExitCode(merged.outcomes);
        writeReportFiles(merged, args.outputs, exitCode);
        std::cout << "obscura-render: merged " << args.inputs.size() << " results file" << (args.inputs.size() == 1 ? "" : "s")
                  << ": " << merged.context.summary << std::endl;
        return exitCode;
    } catch (const InputError& e) {
        std::fprintf(stderr, "obscura-render merge-reports: error: %s\n", e.what());
        return kBadInput;
    }
}

} // namespace obscura::render_tool
