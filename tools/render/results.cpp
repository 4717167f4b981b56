#include "results.h"

#include <fstream>
#include <sstream>

#include "util/error.h"

namespace obscura::render_tool {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const char* const kFormat = "obscura-render results 1";

fs::path folderOf(const fs::path& file) { return fs::absolute(file).parent_path().lexically_normal(); }

std::string relativeTo(const fs::path& folder, const std::string& path) {
    if (path.empty()) return "";
    const fs::path absolute = fs::absolute(path).lexically_normal();
    const fs::path relative = absolute.lexically_relative(folder);
    return (relative.empty() ? absolute : relative).generic_string();
}

std::string resolvedFrom(const fs::path& folder, const std::string& path) {
    if (path.empty() || fs::path(path).is_absolute()) return path;
    return (folder / path).lexically_normal().string();
}

json orNull(const std::string& text) { return text.empty() ? json() : json(text); }
std::string textOf(const json& entry, const char* key) {
    return entry.contains(key) && entry[key].is_string() ? entry[key].get<std::string>() : "";
}

json testJson(const JobOutcome& o, const fs::path& folder) {
    return {{"name", o.job.name},
            {"status", statusName(o.status)},
            {"message", o.message},
            {"warning", orNull(o.warning)},
            {"written", orNull(o.written)},
            {"scene", relativeTo(folder, o.job.scene)},
            {"expected", orNull(relativeTo(folder, o.job.expected))},
            {"output", orNull(relativeTo(folder, o.job.output))},
            {"diff", orNull(relativeTo(folder, o.diff))},
            {"tolerance", o.job.settings.tolerance},
            {"labels", o.job.labels},
            {"skip", orNull(o.job.skip)},
            {"knownFailure", orNull(o.job.knownFailure)},
            {"seconds", o.seconds}};
}

JobOutcome outcomeFrom(const json& entry, const fs::path& folder) {
    JobOutcome o;
    o.job.name = entry.at("name").get<std::string>();
    o.status = statusFromName(entry.at("status").get<std::string>());
    o.message = textOf(entry, "message");
    o.warning = textOf(entry, "warning");
    o.written = textOf(entry, "written");
    o.job.scene = resolvedFrom(folder, textOf(entry, "scene"));
    o.job.expected = resolvedFrom(folder, textOf(entry, "expected"));
    o.job.output = resolvedFrom(folder, textOf(entry, "output"));
    o.diff = resolvedFrom(folder, textOf(entry, "diff"));
    o.job.settings.tolerance = textOf(entry, "tolerance");
    if (entry.contains("labels")) o.job.labels = entry["labels"].get<std::vector<std::string>>();
    o.job.skip = textOf(entry, "skip");
    o.job.knownFailure = textOf(entry, "knownFailure");
    o.seconds = entry.value("seconds", 0.0);
    return o;
}

} // namespace

json resultsJson(const RunResults& results, const fs::path& resultsFile) {
    const fs::path folder = folderOf(resultsFile);
    json tests = json::array();
    for (const auto& o : results.outcomes) tests.push_back(testJson(o, folder));
    return {{"format", kFormat},
            {"suite", results.context.suiteName},
            {"shard", orNull(results.shard)},
            {"device", results.context.device},
            {"tolerance", results.toleranceSpec},
            {"seconds", results.context.seconds},
            {"interruptedBy", orNull(results.interruptedBy)},
            {"tests", tests}};
}

RunResults readResults(const fs::path& resultsFile) {
    std::ifstream in(resultsFile);
    if (!in) throw InputError(resultsFile.string() + ": cannot read the results file");
    std::stringstream text;
    text << in.rdbuf();
    RunResults results;
    try {
        const json document = json::parse(text.str());
        if (document.value("format", "") != kFormat)
            throw InputError("not an obscura-render results file (\"format\" is not \"" + std::string(kFormat) + "\")");
        results.context.suiteName = document.at("suite").get<std::string>();
        results.context.device = document.value("device", "");
        results.toleranceSpec = document.value("tolerance", "");
        results.context.seconds = document.value("seconds", 0.0);
        results.shard = textOf(document, "shard");
        results.interruptedBy = textOf(document, "interruptedBy");
        const fs::path folder = folderOf(resultsFile);
        for (const json& entry : document.at("tests")) results.outcomes.push_back(outcomeFrom(entry, folder));
    } catch (const json::exception& e) {
        throw InputError(resultsFile.string() + ": " + e.what());
    } catch (const InputError& e) {
        throw InputError(resultsFile.string() + ": " + e.what());
    }
    return results;
}

} // namespace obscura::render_tool
