#pragma once
// A preset's settings read from their text ("0.5", "1,0.5,0", "vertex") with every problem
// collected rather than thrown: the caller lists them all at once.
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace obscura::presets {

// A bound that is no bound (ranges print without it).
constexpr double kUnbounded = 3.4e38;

class SettingsReader {
public:
    SettingsReader(const std::map<std::string, std::string>& settings, std::vector<std::string>& errors)
        : settings_(settings), errors_(errors) {}

    bool given(const std::string& name) const { return settings_.count(name) != 0; }
    // Each returns the fallback when the setting is absent or wrong (and notes the error).
    double number(const std::string& name, double fallback, double min, double max, bool minExclusive = false);
    int integer(const std::string& name, int fallback, int min, int max);
    std::array<double, 3> vec3(const std::string& name, std::array<double, 3> fallback, double min, double max);
    std::array<double, 4> vec4(const std::string& name, std::array<double, 4> fallback);
    std::string choice(const std::string& name, const std::string& fallback, const std::vector<std::string>& allowed);
    std::string text(const std::string& name, const std::string& fallback);
    void error(const std::string& name, const std::string& message);

private:
    std::optional<std::vector<double>> numbers(const std::string& name, size_t count);
    const std::map<std::string, std::string>& settings_;
    std::vector<std::string>& errors_;
};

} // namespace obscura::presets
