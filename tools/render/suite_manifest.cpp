#include "suite_manifest.h"

#include <fstream>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validation_results.hpp>
#include <valijson/validator.hpp>

#include "image/image_compare.h"
#include "scene/obscura_extensions.h"
#include "util/error.h"

namespace obscura::render_tool {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const valijson::Schema& manifestSchema() {
    static const json document = json::parse(suiteManifestSchemaText());
    static const std::unique_ptr<valijson::Schema> schema = [] {
        auto s = std::make_unique<valijson::Schema>();
        valijson::SchemaParser parser(valijson::SchemaParser::kDraft7);
        valijson::adapters::NlohmannJsonAdapter adapter(document);
        parser.populateSchema(adapter, *s);
        return s;
    }();
    return *schema;
}

// valijson's context ("<root>", "[scenes]", "[a.gltf]") as a JSON pointer: "/scenes/a.gltf".
std::string pointerOf(const std::vector<std::string>& context) {
    std::string pointer;
    for (size_t i = 1; i < context.size(); ++i) {
        const std::string& step = context[i];
        pointer += "/" + (step.size() >= 2 ? step.substr(1, step.size() - 2) : step);
    }
    return pointer.empty() ? "/" : pointer;
}

void validate(const json& manifest, const std::string& file) {
    valijson::Validator validator(valijson::Validator::kStrongTypes);
    valijson::ValidationResults results;
    valijson::adapters::NlohmannJsonAdapter target(manifest);
    if (validator.validate(manifestSchema(), target, &results)) return;
    std::string message = file + " does not follow its schema (docs/render-tests/obscura-suite.schema.json):";
    valijson::ValidationResults::Error error;
    while (results.popError(error)) {
        // valijson repeats each failure at every enclosing property; the innermost says what broke.
        if (error.description.rfind("Failed to validate against schema associated with property", 0) == 0) continue;
        message += "\n  " + pointerOf(error.context) + ": " + error.description;
    }
    throw InputError(message);
}

std::optional<std::string> stringField(const json& entry, const char* key) {
    if (!entry.contains(key)) return std::nullopt;
    return entry[key].get<std::string>();
}

SceneOverrides overridesFrom(const json& entry, const std::string& where) {
    SceneOverrides o;
    if (entry.contains("width")) o.width = entry["width"].get<uint32_t>();
    if (entry.contains("height")) o.height = entry["height"].get<uint32_t>();
    if (entry.contains("samples")) o.samples = entry["samples"].get<uint32_t>();
    if (entry.contains("camera")) o.camera = entry["camera"].get<int>();
    o.color = stringField(entry, "color");
    o.lighting = stringField(entry, "lighting");
    o.toneMap = stringField(entry, "toneMap");
    o.background = stringField(entry, "background");
    o.tolerance = stringField(entry, "tolerance");
    if (entry.contains("labels")) o.labels = entry["labels"].get<std::vector<std::string>>();
    o.skip = entry.value("skip", "");
    o.knownFailure = entry.value("knownFailure", "");
    // What the schema cannot say: the tolerance's and the background's own syntax.
    try {
        if (o.tolerance) (void)parseTolerance(*o.tolerance);
        if (o.background) (void)scene::parseBackgroundOption(*o.background, "background");
    } catch (const InputError& e) {
        throw InputError(where + ": " + e.what());
    }
    return o;
}

} // namespace

void SceneOverrides::applyTo(SceneSettings& settings) const {
    if (width) settings.width = *width;
    if (height) settings.height = *height;
    if (samples) settings.samples = *samples;
    if (camera) settings.camera = *camera;
    if (color) settings.color = *color;
    if (lighting) settings.lighting = *lighting;
    if (toneMap) settings.toneMap = *toneMap;
    if (background) settings.background = *background;
    if (tolerance) settings.tolerance = *tolerance;
}

bool SuiteManifest::excludes(const std::string& testName) const {
    for (std::string e : exclude) {
        while (!e.empty() && e.back() == '/') e.pop_back();
        if (testName == e || testName.rfind(e + "/", 0) == 0) return true;
    }
    return false;
}

SuiteManifest readSuiteManifest(const fs::path& suiteFolder) {
    SuiteManifest manifest;
    const fs::path file = suiteFolder / kSuiteManifestName;
    std::error_code ec;
    if (!fs::exists(file, ec)) return manifest;
    manifest.file = file.string();
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    if (!in) throw InputError(manifest.file + ": cannot read the suite manifest");
    json document;
    try {
        document = json::parse(text.str());
    } catch (const json::parse_error& e) {
        throw InputError(manifest.file + ": not JSON (" + e.what() + ")");
    }
    validate(document, manifest.file);
    manifest.name = document.value("name", "");
    if (document.contains("defaults")) manifest.defaults = overridesFrom(document["defaults"], manifest.file + ": /defaults");
    if (document.contains("scenes"))
        for (const auto& [name, entry] : document["scenes"].items())
            manifest.scenes[name] = overridesFrom(entry, manifest.file + ": /scenes/" + name);
    if (document.contains("exclude")) manifest.exclude = document["exclude"].get<std::vector<std::string>>();
    return manifest;
}

} // namespace obscura::render_tool
