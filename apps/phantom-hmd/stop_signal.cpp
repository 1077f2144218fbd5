#include "apps/phantom-hmd/stop_signal.h"

#include <csignal>
#include <cstdio>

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

int reportStop(uint32_t rendered, uint32_t asked) {
    const int signal = received;
    if (signal == 0) return 0;
    std::fprintf(stderr, "phantom-hmd: stopped by %s after %u of %u frames; the last frame and the stats are written\n",
                 signal == SIGINT ? "SIGINT" : "SIGTERM", rendered, asked);
    return 128 + signal;
}

}  // namespace phantom::apps
