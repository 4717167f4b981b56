#include "interrupt.h"

#include <csignal>

#include "util/atomic_file.h"

namespace obscura::render_tool {

namespace {

volatile std::sig_atomic_t receivedSignal = 0;
struct sigaction previousInt, previousTerm;

void onSignal(int signal) {
    if (receivedSignal) {
        // Asked twice: no more waiting for the scene in flight.
        removeTemporaryFilesInProgress();
        std::signal(signal, SIG_DFL);
        std::raise(signal);
        return;
    }
    receivedSignal = signal;
}

} // namespace

InterruptHandling::InterruptHandling() {
    struct sigaction action = {};
    action.sa_handler = onSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    sigaction(SIGINT, &action, &previousInt);
    sigaction(SIGTERM, &action, &previousTerm);
}

InterruptHandling::~InterruptHandling() {
    sigaction(SIGINT, &previousInt, nullptr);
    sigaction(SIGTERM, &previousTerm, nullptr);
}

int interruptSignal() { return receivedSignal; }

const char* signalName(int signal) {
    switch (signal) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    default: return "a signal";
    }
}

} // namespace obscura::render_tool
