#include "script.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <sstream>

#include <GLFW/glfw3.h>

#include "util/error.h"

namespace obscura::view {
namespace {

std::string upper(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::toupper(c); });
    return s;
}

struct Arity {
    size_t min, max;
    bool numeric;
};

const std::map<std::string, Arity>& commands() {
    static const std::map<std::string, Arity> table = {
        {"frame", {0, 1, true}},       {"orbit", {2, 2, true}},  {"pan", {2, 2, true}},    {"zoom", {1, 1, true}},
        {"key", {1, 1, false}},        {"camera", {1, 1, true}}, {"light", {1, 1, true}},  {"resize", {2, 2, true}},
        {"screenshot", {1, 1, false}}, {"sleep", {1, 1, true}},  {"cursor", {2, 2, true}},
    };
    return table;
}

} // namespace

void parseKeyName(const std::string& name, int& key, int& mods) {
    mods = 0;
    std::string k = upper(name);
    if (k.rfind("SHIFT+", 0) == 0) {
        mods |= GLFW_MOD_SHIFT;
        k = k.substr(6);
    }
    if (k.size() == 1 && std::isalpha(static_cast<unsigned char>(k[0]))) {
        key = GLFW_KEY_A + (k[0] - 'A');
        return;
    }
    if (k.size() == 1 && std::isdigit(static_cast<unsigned char>(k[0]))) {
        key = GLFW_KEY_0 + (k[0] - '0');
        return;
    }
    if (k.size() >= 2 && k.size() <= 3 && k[0] == 'F' && std::all_of(k.begin() + 1, k.end(), ::isdigit)) {
        const int n = std::stoi(k.substr(1));
        if (n >= 1 && n <= 12) {
            key = GLFW_KEY_F1 + (n - 1);
            return;
        }
    }
    if (k == "ESCAPE" || k == "ESC") {
        key = GLFW_KEY_ESCAPE;
        return;
    }
    throw InputError("unknown key '" + name + "' (expected a letter, a digit, F1-F12 or ESCAPE, optionally shift+)");
}

std::vector<ScriptCommand> loadScript(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) throw InputError(file.string() + ": cannot open the script");
    std::vector<ScriptCommand> out;
    std::string text;
    int lineNumber = 0;
    while (std::getline(in, text)) {
        ++lineNumber;
        if (const auto hash = text.find('#'); hash != std::string::npos) text.resize(hash);
        std::istringstream words(text);
        ScriptCommand c;
        c.line = lineNumber;
        if (!(words >> c.name)) continue;
        for (std::string w; words >> w;) c.args.push_back(w);
        const std::string where = file.string() + ":" + std::to_string(lineNumber) + ": ";
        const auto it = commands().find(c.name);
        if (it == commands().end())
            throw InputError(where + "unknown command '" + c.name +
                             "' (expected frame, orbit, pan, zoom, key, camera, light, resize, screenshot, sleep or cursor)");
        if (c.args.size() < it->second.min || c.args.size() > it->second.max)
            throw InputError(where + "'" + c.name + "' takes " + std::to_string(it->second.min) +
                             (it->second.max != it->second.min ? "-" + std::to_string(it->second.max) : "") +
                             " argument(s), got " + std::to_string(c.args.size()));
        if (it->second.numeric)
            for (const auto& a : c.args) {
                size_t used = 0;
                double v = 0;
                try {
                    v = std::stod(a, &used);
                } catch (const std::exception&) {
                    used = 0;
                }
                if (used != a.size()) throw InputError(where + "'" + c.name + "' expects numbers, got '" + a + "'");
                c.numbers.push_back(v);
            }
        if (c.name == "key") {
            int key = 0, mods = 0;
            try {
                parseKeyName(c.args[0], key, mods);
            } catch (const InputError& e) {
                throw InputError(where + e.what());
            }
        }
        if ((c.name == "resize" && (c.numbers[0] < 1 || c.numbers[1] < 1)) ||
            (c.name == "frame" && !c.numbers.empty() && c.numbers[0] < 0) || (c.name == "zoom" && c.numbers[0] <= 0) ||
            (c.name == "sleep" && c.numbers[0] < 0) || (c.name == "camera" && c.numbers[0] < 0))
            throw InputError(where + "'" + c.name + "': argument out of range");
        out.push_back(std::move(c));
    }
    return out;
}

} // namespace obscura::view
