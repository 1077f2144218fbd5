#include "apps/phantom-hmd/stop_signal.h"

#include <csignal>

namespace phantom::apps {
namespace {

volatile std::sig_atomic_t received = 0;

void onStopSignal(int signal) { received = signal; }

}  // namespace

void catchStopSignals() {
    struct sigaction action {};
    action.sa_handler = onStopSignal;
    action.sa_flags = SA_RESTART;  // a write or wait the signal lands in goes on
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
}

int stopSignal() { return received; }

int stoppedExitCode(int signal) { return 128 + signal; }

}  // namespace phantom::apps
