#pragma once
// obscura-render merge-reports [--junit FILE] [--html PAGE|FOLDER] [--results FILE] [--suite-name NAME]
//                              RESULTS.json...
// Merges the --results files of a suite's shards (--shard K/N) into one JUnit file, one HTML
// report and one results file, as one unsharded run would have written them: the tests sorted by
// name, the summary and the exit code (the most severe of the tests') of them all. A test in two
// files, or files of two suites (without --suite-name), is bad input.
namespace obscura::render_tool {

// argv[0] is "merge-reports".
int mergeReports(int argc, char** argv);

} // namespace obscura::render_tool
