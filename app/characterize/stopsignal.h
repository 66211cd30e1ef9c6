#pragma once
// SIGINT / SIGTERM during a run: the run stops between two requests, keeping what it measured
// in the recording, and says so (exit 1). Taken by a thread of its own (sigwait), so the
// network waits are never cut half way through an answer; stdin is closed so that a hand step
// waiting for Enter ends too.

namespace radar::characterize {

void startStopSignalThread();
bool stopRequested();

} // namespace radar::characterize
