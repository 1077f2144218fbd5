// SIGINT and SIGTERM end a run at the next frame boundary instead of killing it mid-frame, so that
// the frames in flight finish and the run still writes its image and stats.
#pragma once

#include <cstdint>

namespace phantom::apps {

// Installs the handlers (once); until then the signals keep their default action.
void catchStopSignals();
// The signal that asked the run to stop, or 0.
int stopSignal();
// For a run that a signal stopped after `rendered` of `asked` frames: says so on stderr and returns
// 128 + signal, the code a shell reports for a process killed by it. 0 when no signal came.
int reportStop(uint32_t rendered, uint32_t asked);

}  // namespace phantom::apps
