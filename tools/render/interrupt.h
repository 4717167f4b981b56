#pragma once
// SIGINT and SIGTERM during a batch. The first asks the batch to stop: the scene in flight
// finishes (its files are written whole), the rest are not run, the summary and the reports
// are written, and the program exits 128 + the signal (130, 143). A second signal ends the
// process at once, removing the temporary files being written (util/atomic_file.h) first.
namespace obscura::render_tool {

class InterruptHandling {
public:
    InterruptHandling();  // installs the handlers
    ~InterruptHandling(); // restores the ones before
    InterruptHandling(const InterruptHandling&) = delete;
    InterruptHandling& operator=(const InterruptHandling&) = delete;
};

// 0 until SIGINT or SIGTERM arrives, then that signal's number.
int interruptSignal();
// "SIGINT", "SIGTERM"
const char* signalName(int signal);

} // namespace obscura::render_tool
