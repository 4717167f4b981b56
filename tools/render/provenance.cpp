#include "provenance.h"

#include <map>

#include "util/version.h"

namespace obscura::render_tool {

namespace {

const char* const kPrefix = "Obscura ";
// Recorded but not compared.
const char* const kNotCompared[] = {"Obscura version", "Obscura git revision"};

// tEXt holds Latin-1 without control characters: anything else becomes '?'.
std::string printable(const std::string& text) {
    std::string out;
    for (unsigned char c : text) out += (c >= 0x20 && c < 0x7f) ? char(c) : '?';
    return out;
}

bool compared(const std::string& keyword) {
    if (keyword.rfind(kPrefix, 0) != 0) return false;
    for (const char* skipped : kNotCompared)
        if (keyword == skipped) return false;
    return true;
}

} // namespace

PngText provenanceOf(const Job& job, uint32_t width, uint32_t height, const RunDevice& device) {
    const SceneSettings& s = job.settings;
    PngText text = {
        {"Software", std::string("obscura-render ") + obscuraVersion()},
        {"Obscura version", obscuraVersion()},
        {"Obscura git revision", gitRevision()},
        {"Obscura device", device.name},
        {"Obscura driver", device.driver},
        {"Obscura width", std::to_string(width)},
        {"Obscura height", std::to_string(height)},
        {"Obscura camera", s.camera < 0 ? "default" : std::to_string(s.camera)},
        {"Obscura samples", std::to_string(s.samples)},
        {"Obscura color", s.color},
        {"Obscura lighting", s.lighting.empty() ? "the scene's default" : s.lighting},
        {"Obscura tone map", s.toneMap},
        {"Obscura background", s.background.empty() ? "the scene's" : s.background},
    };
    for (auto& entry : text) entry.second = printable(entry.second);
    return text;
}

std::string provenanceDifferences(const PngText& golden, const PngText& now) {
    std::map<std::string, std::string> made;
    for (const auto& [keyword, value] : golden)
        if (compared(keyword)) made[keyword] = value;
    if (made.empty()) return "";
    std::string out;
    for (const auto& [keyword, value] : now) {
        if (!compared(keyword)) continue;
        const auto then = made.find(keyword);
        const std::string before = then == made.end() ? "not recorded" : then->second;
        if (before == value) continue;
        out += (out.empty() ? "" : "; ") + keyword.substr(std::string(kPrefix).size()) + " " + value + " here, " + before +
               " in the expected image";
    }
    return out.empty() ? "" : "the expected image was made with other settings or on another device: " + out;
}

} // namespace obscura::render_tool
