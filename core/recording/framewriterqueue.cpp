#include "framewriterqueue.h"

namespace radar::recording {

FrameWriterQueue::FrameWriterQueue(Recorder &recorder, std::size_t capacity)
    : m_recorder(recorder), m_capacity(capacity ? capacity : 1), m_thread([this] { run(); })
{
}

FrameWriterQueue::~FrameWriterQueue() { finish(); }

bool FrameWriterQueue::push(Frame frame)
{
    {
        std::lock_guard lock(m_mutex);
        if (m_failed || m_stop)
            return false;
        if (m_frames.size() >= m_capacity) {
            ++m_dropped;
            return true;
        }
        m_frames.push_back(std::move(frame));
    }
    m_ready.notify_one();
    return true;
}

void FrameWriterQueue::run()
{
    std::unique_lock lock(m_mutex);
    while (true) {
        m_ready.wait(lock, [this] { return m_stop || !m_frames.empty(); });
        if (m_frames.empty() && m_stop)
            break;
        Frame frame = std::move(m_frames.front());
        m_frames.pop_front();
        m_busy = true;
        lock.unlock();
        const bool ok = m_recorder.writeFrame(frame);
        lock.lock();
        m_busy = false;
        if (!ok && m_recorder.failed()) {
            m_failed = true;
            m_error = m_recorder.error();
            m_frames.clear();
        } else if (!ok) {
            ++m_rejected;
            if (m_error.empty())
                m_error = m_recorder.lastError();
        }
    }
}

bool FrameWriterQueue::finish()
{
    {
        std::lock_guard lock(m_mutex);
        m_stop = true;
    }
    m_ready.notify_all();
    if (m_thread.joinable())
        m_thread.join();
    std::lock_guard lock(m_mutex);
    return !m_failed;
}

std::uint64_t FrameWriterQueue::dropped() const
{
    std::lock_guard lock(m_mutex);
    return m_dropped;
}

std::uint64_t FrameWriterQueue::queued() const
{
    std::lock_guard lock(m_mutex);
    return m_frames.size() + (m_busy ? 1 : 0);
}

std::uint64_t FrameWriterQueue::rejected() const
{
    std::lock_guard lock(m_mutex);
    return m_rejected;
}

bool FrameWriterQueue::failed() const
{
    std::lock_guard lock(m_mutex);
    return m_failed;
}

std::string FrameWriterQueue::error() const
{
    std::lock_guard lock(m_mutex);
    return m_error;
}

} // namespace radar::recording
