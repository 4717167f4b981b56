#include "scene/extension_schema.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <optional>
#include <set>
#include <vector>

#include <nlohmann/json.hpp>
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validation_results.hpp>
#include <valijson/validator.hpp>

#include "util/error.h"

namespace obscura::scene {
namespace {

using nlohmann::json;

struct CompiledSchema {
    json document; // the schema as JSON: the rules are described from it
    valijson::Schema schema;
};

const CompiledSchema& schemaOf(const std::string& extension) {
    static std::mutex mutex;
    static std::map<std::string, std::unique_ptr<CompiledSchema>> compiled;
    std::lock_guard<std::mutex> lock(mutex);
    auto& slot = compiled[extension];
    if (!slot) {
        const auto& texts = embeddedExtensionSchemas();
        const auto text = texts.find(extension);
        if (text == texts.end()) throw std::logic_error("no JSON Schema embedded for " + extension);
        auto s = std::make_unique<CompiledSchema>();
        s->document = json::parse(text->second);
        valijson::SchemaParser parser(valijson::SchemaParser::kDraft7);
        valijson::adapters::NlohmannJsonAdapter adapter(s->document);
        parser.populateSchema(adapter, s->schema);
        slot = std::move(s);
    }
    return *slot;
}

// The schema node describing the value at `steps` below the root: through properties,
// additionalProperties, items (one schema or a tuple) and, where a node is a oneOf of forms, the
// form whose "type" the value has.
const json* schemaAt(const json& root, const json& value, const std::vector<std::string>& steps) {
    const json* node = &root;
    const json* v = &value;
    for (const std::string& step : steps) {
        if (!node->contains("properties") && !node->contains("items") && node->contains("oneOf")) {
            const json* form = nullptr;
            for (const json& f : (*node)["oneOf"]) {
                const std::string type = f.value("type", "");
                if ((type == "array" && v->is_array()) || (type == "object" && v->is_object())) form = &f;
            }
            if (!form) return nullptr;
            node = form;
        }
        if (v->is_array()) {
            const size_t i = std::stoul(step);
            if (!node->contains("items")) return nullptr;
            const json& items = (*node)["items"];
            if (items.is_array()) {
                if (i >= items.size()) return nullptr;
                node = &items[i];
            } else {
                node = &items;
            }
            v = &(*v)[i];
        } else if (v->is_object()) {
            if (node->contains("properties") && (*node)["properties"].contains(step))
                node = &(*node)["properties"][step];
            else
                return nullptr;
            v = &(*v)[step];
        } else {
            return nullptr;
        }
    }
    return node;
}

std::string joinNames(const std::vector<std::string>& names) {
    std::string out;
    for (size_t i = 0; i < names.size(); ++i) {
        if (i > 0) out += i + 1 == names.size() ? " or " : ", ";
        out += names[i];
    }
    return out;
}

std::string bound(double v) {
    if (v == std::floor(v) && std::fabs(v) < 1e15) return std::to_string(int64_t(v));
    json j = v;
    return j.dump();
}

bool isFloatBound(const json& node, const char* key) {
    return node.contains(key) && std::fabs(node[key].get<double>()) >= double(std::numeric_limits<float>::max());
}

// What a schema node allows, in the loader's words: "an integer in 1..64", "MODULATE, ...";
// `typeError`: the value has another type than the node's.
std::string ruleOf(const json& node, bool typeError) {
    if (node.contains("enum")) {
        std::vector<std::string> names;
        for (const json& e : node["enum"]) {
            const std::string name = e.get<std::string>();
            const bool upper = name.find_first_of("abcdefghijklmnopqrstuvwxyz") == std::string::npos;
            names.push_back(upper ? name : "\"" + name + "\"");
        }
        return (typeError ? "expected a string (" + joinNames(names) + ")" : "expected " + joinNames(names));
    }
    const std::string type = node.value("type", "");
    if (type == "string") return "expected a string";
    if (type == "object") return "expected an object";
    if (type == "array") {
        const std::string count = node.contains("minItems") ? std::to_string(node["minItems"].get<int>()) : "some";
        const json items = node.contains("items") && node["items"].is_object() ? node["items"] : json::object();
        return "expected an array of " + count + (items.value("type", "") == "integer" ? " integers" : " numbers");
    }
    if (type == "integer" || type == "number") {
        const std::string what = type == "integer" ? "an integer" : "a number";
        if (typeError) return "expected " + what;
        const bool lo = node.contains("minimum") && !isFloatBound(node, "minimum");
        const bool hi = node.contains("maximum") && !isFloatBound(node, "maximum");
        if (lo && hi) return "expected " + what + " in " + bound(node["minimum"]) + ".." + bound(node["maximum"]);
        if (lo) return "expected " + what + " >= " + bound(node["minimum"]) + " (and within the float range)";
        if (hi) return "expected " + what + " <= " + bound(node["maximum"]);
        return "expected a finite number (within the float range)";
    }
    if (node.contains("oneOf")) { // a value of several forms: [r, g, b, a] or "environment"
        std::vector<std::string> forms;
        for (const json& form : node["oneOf"]) forms.push_back(ruleOf(form, false).substr(std::string("expected ").size()));
        return "expected " + joinNames(forms);
    }
    return "expected a value its schema allows";
}

bool startsWith(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

// The text between the last pair of single quotes of a valijson message: the property it names.
std::string quotedName(const std::string& description) {
    const size_t end = description.rfind('\'');
    const size_t begin = end == std::string::npos ? end : description.rfind('\'', end - 1);
    return begin == std::string::npos ? std::string() : description.substr(begin + 1, end - begin - 1);
}

// The names a node's oneOf chooses between when each form only requires one property.
std::vector<std::string> exactlyOneOf(const json& node) {
    std::vector<std::string> names;
    if (!node.contains("oneOf")) return names;
    for (const json& form : node["oneOf"]) {
        if (form.size() != 1 || !form.contains("required") || form["required"].size() != 1) return {};
        names.push_back(form["required"][0].get<std::string>());
    }
    return names;
}

// valijson reports each failure again at every enclosing property, item and condition.
bool repeatsAnInnerError(const std::string& d) {
    return startsWith(d, "Failed to validate against schema associated with property") ||
           startsWith(d, "Failed to validate item #") || startsWith(d, "Failed to validate against additional properties") ||
           startsWith(d, "Failed to validate against a conditional schema") ||
           startsWith(d, "Failed to validate against dependent schema") ||
           startsWith(d, "Failed to validate against child schema #");
}

// Where an error is: its JSON path, the value there (null where the path leaves the value) and
// the steps from the object checked.
struct ErrorPlace {
    std::string where;
    const json* value = nullptr;
    std::vector<std::string> steps;
};

// valijson's context: "<root>", then "[key]" or "[index]" per step.
ErrorPlace placeOf(const std::vector<std::string>& context, const json& value, const std::string& path) {
    ErrorPlace place{path, &value, {}};
    for (size_t i = 1; i < context.size(); ++i) {
        const std::string& c = context[i];
        const std::string step = c.size() >= 2 ? c.substr(1, c.size() - 2) : c;
        place.steps.push_back(step);
        const json* v = place.value;
        if (v && v->is_array()) {
            place.where += "[" + step + "]";
            const size_t index = std::stoul(step);
            place.value = index < v->size() ? &(*v)[index] : nullptr;
        } else {
            place.where += "." + step;
            place.value = v && v->is_object() && v->contains(step) ? &(*v)[step] : nullptr;
        }
    }
    return place;
}

// A missing required property; none where a oneOf's own error says it.
std::optional<std::string> missingPropertyMessage(const std::string& d, const ErrorPlace& at, const json* node) {
    const std::string name = quotedName(d);
    const auto alternatives = node ? exactlyOneOf(*node) : std::vector<std::string>{};
    if (std::find(alternatives.begin(), alternatives.end(), name) != alternatives.end()) return std::nullopt;
    const json* v = at.value;
    // "if": {"required": ["background"], ...}, "then": {"required": ["source"]}: name the field that needs it.
    if (node && v && node->contains("if") && node->contains("then")) {
        const json required = (*node)["then"].value("required", json::array());
        const json given = (*node)["if"].value("required", json::array());
        if (std::find(required.begin(), required.end(), name) != required.end() && given.size() == 1 &&
            v->contains(given[0].get<std::string>())) {
            const std::string key = given[0].get<std::string>();
            return at.where + "." + key + ": " + (*v)[key].dump() + " needs \"" + name + "\" beside it, but " + at.where +
                   " has no \"" + name + "\"";
        }
    }
    return at.where + ": missing \"" + name + "\"";
}

// "dependencies": {"sphereMap": ["source"]}: name the field that needs it.
std::string missingDependencyMessage(const std::string& d, const ErrorPlace& at, const json* node) {
    const std::string needed = quotedName(d);
    std::string needing;
    if (node && node->contains("dependencies"))
        for (const auto& [key, list] : (*node)["dependencies"].items())
            if (at.value && at.value->contains(key) && list.is_array() &&
                std::find(list.begin(), list.end(), needed) != list.end())
                needing = key;
    return (needing.empty() ? at.where : at.where + "." + needing) + ": needs \"" + needed + "\" beside it, but " + at.where +
           " has no \"" + needed + "\"";
}

std::string oneOfMessage(const std::string& d, const ErrorPlace& at, const json* node) {
    const auto alternatives = node ? exactlyOneOf(*node) : std::vector<std::string>{};
    if (alternatives.empty() || !at.value)
        return at.where + ": " + (node ? ruleOf(*node, false) : d) + (at.value ? ", got " + at.value->dump() : "");
    int given = 0;
    for (const auto& a : alternatives) given += at.value->contains(a) ? 1 : 0;
    std::vector<std::string> quoted;
    for (const auto& a : alternatives) quoted.push_back("\"" + a + "\"");
    return at.where + ": expected exactly one of " + joinNames(quoted) + ", got " + std::to_string(given);
}

// A type, enum, range or count: the rule the schema gives, and the value (shortened).
std::string ruleMessage(const std::string& d, const ErrorPlace& at, const json* node) {
    const json* v = at.value;
    const bool typeError = startsWith(d, "Value type not permitted") || (node && node->contains("enum") && v && !v->is_string());
    std::string rule = node ? ruleOf(*node, typeError) : d;
    std::string got = v ? v->dump() : "";
    if (got.size() > 60) got = got.substr(0, 57) + "...";
    return at.where + ": " + rule + (v ? ", got " + got : "");
}

// One error in the words of the schema's rule; none where another error says it.
std::optional<std::string> messageOf(const std::string& d, const ErrorPlace& at, const json* node) {
    if (startsWith(d, "Object contains a property that could not be validated"))
        return at.where + "." + quotedName(d) + ": unknown field";
    if (startsWith(d, "Missing required property")) return missingPropertyMessage(d, at, node);
    if (startsWith(d, "Missing dependency")) return missingDependencyMessage(d, at, node);
    if (startsWith(d, "Failed to validate against any child schemas allowed by oneOf") ||
        startsWith(d, "Failed to validate against exactly one child schema"))
        return oneOfMessage(d, at, node);
    return ruleMessage(d, at, node);
}

} // namespace

void validateExtension(const json& value, const std::string& extension, const std::string& path) {
    const CompiledSchema& compiled = schemaOf(extension);
    valijson::Validator validator(valijson::Validator::kStrongTypes);
    valijson::ValidationResults results;
    valijson::adapters::NlohmannJsonAdapter target(value);
    if (validator.validate(compiled.schema, target, &results)) return;

    std::vector<std::string> messages;
    std::set<std::string> seen;
    valijson::ValidationResults::Error error;
    while (results.popError(error)) {
        if (repeatsAnInnerError(error.description)) continue;
        const ErrorPlace at = placeOf(error.context, value, path);
        const auto message = messageOf(error.description, at, schemaAt(compiled.document, value, at.steps));
        if (message && seen.insert(*message).second) messages.push_back(*message);
    }
    if (messages.empty()) messages.push_back(path + ": does not match its JSON Schema");
    if (messages.size() == 1) throw InputError(messages[0]);
    std::string all = std::to_string(messages.size()) + " errors (" + extension + "'s JSON Schema):";
    for (const auto& m : messages) all += "\n  " + m;
    throw InputError(all);
}

} // namespace obscura::scene
