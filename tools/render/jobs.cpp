#include "jobs.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "shard.h"
#include "suite.h"
#include "util/error.h"

namespace obscura::render_tool {

namespace fs = std::filesystem;

namespace {

std::string under(const fs::path& folder, const std::string& path) {
    if (path.empty() || fs::path(path).is_absolute() || folder.empty()) return path;
    return (folder / path).lexically_normal().string();
}

void addListJobs(const Arguments& args, std::vector<Job>& jobs) {
    std::ifstream in(args.list);
    if (!in) throw InputError(args.list + ": cannot read the list file");
    const fs::path folder = fs::path(args.list).parent_path();
    const fs::path outFolder = args.outDir.empty() ? folder : fs::path(args.outDir);
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
        ++number;
        const size_t first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos || line[first] == '#') continue;
        std::istringstream fields(line);
        Job job;
        std::string extra;
        const std::string where = args.list + ":" + std::to_string(number);
        if (!(fields >> job.scene >> job.output) || (fields >> job.expected && fields >> extra)) {
            job = Job{};
            job.name = where;
            job.refused = where + ": expected \"SCENE OUTPUT.png [EXPECTED.png]\", got \"" + line + "\"";
            jobs.push_back(job);
            continue;
        }
        job.name = job.scene;
        job.settings = args.settings;
        job.scene = under(folder, job.scene);
        job.output = under(outFolder, job.output);
        job.expected = under(folder, job.expected);
        jobs.push_back(job);
    }
}

} // namespace

std::vector<Job> collectJobs(const Arguments& args) {
    std::vector<Job> jobs;
    for (size_t i = 0; i < args.scenes.size(); ++i) {
        Job job;
        job.scene = args.scenes[i];
        job.name = args.scenes[i];
        job.settings = args.settings;
        if (i < args.outputs.size()) job.output = under(args.outDir, args.outputs[i]);
        if (i < args.expects.size()) job.expected = args.expects[i];
        jobs.push_back(job);
    }
    if (!args.list.empty()) addListJobs(args, jobs);
    jobs = selectShard(std::move(jobs), args.shard);
    if (!args.suite.empty())
        for (Job& job : collectSuite(args).jobs) jobs.push_back(std::move(job));
    return jobs;
}

std::string diffPathFor(const std::string& output) {
    fs::path p(output);
    const std::string stem = p.extension() == ".png" ? p.stem().string() : p.filename().string();
    return (p.parent_path() / (stem + ".diff.png")).string();
}

} // namespace obscura::render_tool
