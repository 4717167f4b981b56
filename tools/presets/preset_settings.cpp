#include "preset_settings.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "util/formatted.h"

namespace obscura::presets {
namespace {

// A whole token as a finite double (within the float range: the scene stores floats).
std::optional<double> parseNumber(const std::string& token) {
    if (token.empty()) return std::nullopt;
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(token.c_str(), &end);
    if (end != token.c_str() + token.size() || errno == ERANGE || !std::isfinite(v) ||
        std::fabs(v) > double(std::numeric_limits<float>::max()))
        return std::nullopt;
    return v;
}

std::string range(double min, double max, bool minExclusive) {
    const bool noMax = max >= kUnbounded;
    if (noMax) return formatted("%s %g", minExclusive ? ">" : ">=", min);
    return formatted("%s%g..%g", minExclusive ? "(exclusive) " : "", min, max);
}

} // namespace

void SettingsReader::error(const std::string& name, const std::string& message) {
    errors_.push_back("--" + name + ": " + message);
}

std::optional<std::vector<double>> SettingsReader::numbers(const std::string& name, size_t count) {
    const std::string& value = settings_.at(name);
    std::vector<double> out;
    std::stringstream in(value);
    std::string token;
    while (std::getline(in, token, ',')) {
        const auto v = parseNumber(token);
        if (!v) {
            error(name, "expected " +
                            (count == 1 ? std::string("a number") : std::to_string(count) + " numbers separated by commas") +
                            ", got '" + value + "'");
            return std::nullopt;
        }
        out.push_back(*v);
    }
    if (out.size() != count) {
        error(name, "expected " + std::to_string(count) + (count == 1 ? " number" : " numbers separated by commas") + ", got '" +
                        value + "'");
        return std::nullopt;
    }
    return out;
}

double SettingsReader::number(const std::string& name, double fallback, double min, double max, bool minExclusive) {
    if (!given(name)) return fallback;
    const auto v = numbers(name, 1);
    if (!v) return fallback;
    const double x = (*v)[0];
    if (x < min || x > max || (minExclusive && x == min)) {
        error(name, "expected a number " + range(min, max, minExclusive) + ", got " + settings_.at(name));
        return fallback;
    }
    return x;
}

int SettingsReader::integer(const std::string& name, int fallback, int min, int max) {
    if (!given(name)) return fallback;
    const auto v = numbers(name, 1);
    if (!v) return fallback;
    const double x = (*v)[0];
    if (x != std::floor(x) || x < min || x > max) {
        error(name, formatted("expected an integer %d..%d, got %s", min, max, settings_.at(name).c_str()));
        return fallback;
    }
    return int(x);
}

std::array<double, 3> SettingsReader::vec3(const std::string& name, std::array<double, 3> fallback, double min, double max) {
    if (!given(name)) return fallback;
    const auto v = numbers(name, 3);
    if (!v) return fallback;
    for (const double x : *v)
        if (x < min || x > max) {
            error(name, "expected each of the 3 numbers " + range(min, max, false) + ", got " + settings_.at(name));
            return fallback;
        }
    return {(*v)[0], (*v)[1], (*v)[2]};
}

std::array<double, 4> SettingsReader::vec4(const std::string& name, std::array<double, 4> fallback) {
    if (!given(name)) return fallback;
    const auto v = numbers(name, 4);
    if (!v) return fallback;
    return {(*v)[0], (*v)[1], (*v)[2], (*v)[3]};
}

std::string SettingsReader::choice(const std::string& name, const std::string& fallback,
                                   const std::vector<std::string>& allowed) {
    if (!given(name)) return fallback;
    const std::string& value = settings_.at(name);
    for (const auto& a : allowed)
        if (a == value) return value;
    std::string list;
    for (size_t i = 0; i < allowed.size(); ++i) list += (i ? (i + 1 == allowed.size() ? " or " : ", ") : "") + allowed[i];
    error(name, "expected " + list + ", got '" + value + "'");
    return fallback;
}

std::string SettingsReader::text(const std::string& name, const std::string& fallback) {
    if (!given(name)) return fallback;
    if (settings_.at(name).empty()) error(name, "expected a value, got an empty one");
    return settings_.at(name);
}

} // namespace obscura::presets
