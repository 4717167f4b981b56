#pragma once
// A private X server for one test: Xvfb started with -displayfd (it picks a free display
// number itself, so parallel ctest runs do not collide) and stopped by its pid.
#include <string>

#include <sys/types.h>

namespace obscura::test {

class XvfbDisplay {
public:
    XvfbDisplay();
    ~XvfbDisplay();
    XvfbDisplay(const XvfbDisplay&) = delete;
    XvfbDisplay& operator=(const XvfbDisplay&) = delete;

    bool running() const { return !display_.empty(); }
    const std::string& display() const { return display_; } // ":N"
    const std::string& error() const { return error_; }      // why it did not start
    // "DISPLAY=:N " to put in front of a command line.
    std::string environment() const { return "DISPLAY=" + display_ + " "; }

private:
    pid_t pid_ = -1;
    std::string display_, error_;
};

} // namespace obscura::test
