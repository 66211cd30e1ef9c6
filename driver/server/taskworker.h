#pragma once
// A thread for the work a command needs that would freeze the network thread (parsing and
// building a scene of up to 4 MiB takes far longer than the 50 ms other clients may wait).
// Jobs run one at a time in the order submitted; the connection that submitted one is parked
// (Wait::Kind::Task) until its result is there, so its answers and errors stay in order while
// every other connection is served.

#include "scpierror.h"

#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

namespace radar::server {

struct TaskResult {
    std::atomic<bool> done{false};
    protocol::ScpiError error; // written before done is set, read only after
};

class TaskWorker {
public:
    using Job = std::function<protocol::ScpiError()>;

    // `onDone` runs on the worker after each job (the server wakes its network thread with it).
    explicit TaskWorker(std::function<void()> onDone);
    ~TaskWorker();
    TaskWorker(const TaskWorker &) = delete;
    TaskWorker &operator=(const TaskWorker &) = delete;

    std::shared_ptr<const TaskResult> submit(Job job);
    // Finishes the running job and drops the queued ones (their results never complete: the
    // server stops with its connections).
    void stop();

private:
    struct Item {
        Job job;
        std::shared_ptr<TaskResult> result;
    };
    void run();

    std::function<void()> m_onDone;
    std::mutex m_mutex;
    std::condition_variable m_cv;
    std::deque<Item> m_queue;
    bool m_stopping = false;
    std::thread m_thread;
};

} // namespace radar::server
