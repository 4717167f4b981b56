#pragma once
// A minimal leveled log to stderr. OBSCURA_LOG=debug|info|warn|error sets the threshold.
#include <string>

namespace obscura {

enum class LogLevel { Debug = 0, Info = 1, Warn = 2, Error = 3 };

void logMessage(LogLevel level, const std::string& message);
void setLogLevel(LogLevel level);
// Warns once per distinct key (e.g. "zero normal in mesh 3"), so a bad mesh cannot flood the log.
void warnOnce(const std::string& key, const std::string& message);

} // namespace obscura
