#include "util/log.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <set>

namespace obscura {
namespace {

LogLevel initialLevel() {
    const char* env = std::getenv("OBSCURA_LOG");
    if (!env) return LogLevel::Warn;
    if (!std::strcmp(env, "debug")) return LogLevel::Debug;
    if (!std::strcmp(env, "info")) return LogLevel::Info;
    if (!std::strcmp(env, "error")) return LogLevel::Error;
    return LogLevel::Warn;
}

LogLevel& threshold() {
    static LogLevel level = initialLevel();
    return level;
}

std::mutex& logMutex() {
    static std::mutex m;
    return m;
}

} // namespace

void setLogLevel(LogLevel level) { threshold() = level; }

void logMessage(LogLevel level, const std::string& message) {
    if (level < threshold()) return;
    static const char* names[] = {"debug", "info", "warning", "error"};
    std::lock_guard<std::mutex> lock(logMutex());
    std::fprintf(stderr, "obscura: %s: %s\n", names[int(level)], message.c_str());
}

void warnOnce(const std::string& key, const std::string& message) {
    static std::set<std::string> seen;
    {
        std::lock_guard<std::mutex> lock(logMutex());
        if (!seen.insert(key).second) return;
    }
    logMessage(LogLevel::Warn, message);
}

} // namespace obscura
