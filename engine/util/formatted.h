#pragma once
// printf formatting into a std::string, for numbers in reports and progress lines.
#include <string>

namespace obscura {

std::string formatted(const char* format, ...) __attribute__((format(printf, 1, 2)));

} // namespace obscura
