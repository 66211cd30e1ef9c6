#pragma once
// SIGINT / SIGTERM for the command-line programs: taken by a thread of its own (sigwait), so
// the network waits of the main thread are never cut half way through an answer; the program
// looks at the flag between two requests and ends cleanly, keeping what it recorded. stdin is
// closed as well, so that a wait for Enter (radar-characterize's hand steps) ends at once.

#include <atomic>

namespace radar::cli {

// Blocks the two signals in the calling thread (call it first in main(), before any thread
// starts, so every later thread inherits the mask) and starts the thread that takes them.
void startStopSignalThread();
bool stopRequested();
// The flag itself, for code that takes a reference to it (radar-record's session).
const std::atomic<bool> &stopFlag();

} // namespace radar::cli
