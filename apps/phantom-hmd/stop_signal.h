// SIGINT and SIGTERM end a run at the next frame boundary instead of killing it mid-frame, so that
// the frames in flight finish and the run still writes its image and stats.
#pragma once

namespace phantom::apps {

// Installs the handlers (once); until then the signals keep their default action.
void catchStopSignals();
// The signal that asked the run to stop, or 0.
int stopSignal();
// The exit code of a run stopped by `signal`: 128 + signal, as a shell reports one killed by it.
int stoppedExitCode(int signal);

}  // namespace phantom::apps
