#include "list_tests.h"

#include <iostream>

namespace obscura::render_tool {

namespace {

nlohmann::json reasonOrNull(const std::string& reason) { return reason.empty() ? nlohmann::json() : nlohmann::json(reason); }

} // namespace

nlohmann::json testListJson(const Suite& suite) {
    nlohmann::json tests = nlohmann::json::array();
    for (const Job& job : suite.jobs)
        tests.push_back({{"name", job.name},
                         {"labels", job.labels},
                         {"skip", reasonOrNull(job.skip)},
                         {"knownFailure", reasonOrNull(job.knownFailure)}});
    return {{"suite", suite.name}, {"tests", tests}};
}

int printTestList(const Arguments& args) {
    std::cout << testListJson(collectSuite(args)).dump(2) << std::endl;
    return kSuccess;
}

} // namespace obscura::render_tool
