#include "stopsignal.h"

#include <csignal>
#include <pthread.h>
#include <thread>
#include <unistd.h>

namespace radar::cli {

namespace {
std::atomic<bool> g_stop{false};
}

void startStopSignalThread()
{
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &set, nullptr);
    std::thread([set] {
        int sig = 0;
        sigwait(&set, &sig);
        g_stop = true;
        ::close(STDIN_FILENO); // a wait for Enter ends at once
    }).detach();
}

bool stopRequested()
{
    return g_stop.load();
}

const std::atomic<bool> &stopFlag()
{
    return g_stop;
}

} // namespace radar::cli
