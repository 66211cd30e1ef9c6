#include "taskworker.h"

#include <exception>

#include <sys/resource.h>
#include <unistd.h>

namespace radar::server {

TaskWorker::TaskWorker(std::function<void()> onDone) : m_onDone(std::move(onDone))
{
    m_thread = std::thread([this] { run(); });
}

TaskWorker::~TaskWorker()
{
    stop();
}

std::shared_ptr<const TaskResult> TaskWorker::submit(Job job)
{
    auto result = std::make_shared<TaskResult>();
    {
        std::lock_guard lock(m_mutex);
        m_queue.push_back({std::move(job), result});
    }
    m_cv.notify_one();
    return result;
}

void TaskWorker::stop()
{
    {
        std::lock_guard lock(m_mutex);
        m_stopping = true;
        m_queue.clear();
    }
    m_cv.notify_one();
    if (m_thread.joinable())
        m_thread.join();
}

void TaskWorker::run()
{
    // Below the network thread: on a 2-core machine a scene being parsed must not take the CPU
    // the network thread needs to answer the other clients. (Raising one's nice needs no rights.)
    [[maybe_unused]] int rc = setpriority(PRIO_PROCESS, static_cast<id_t>(::gettid()), 10);
    while (true) {
        Item item;
        {
            std::unique_lock lock(m_mutex);
            m_cv.wait(lock, [this] { return m_stopping || !m_queue.empty(); });
            if (m_stopping)
                return;
            item = std::move(m_queue.front());
            m_queue.pop_front();
        }
        // A job reports its own errors; an exception escaping one must not end the server
        // (this thread dying would take the process with it).
        try {
            item.result->error = item.job();
        } catch (const std::exception &e) {
            item.result->error = {protocol::code::ExecutionError, std::string("internal error: ") + e.what()};
        } catch (...) {
            item.result->error = {protocol::code::ExecutionError, "internal error"};
        }
        item.result->done.store(true, std::memory_order_release);
        if (m_onDone)
            m_onDone();
    }
}

} // namespace radar::server
