#include "framewriterqueue.h"

#include <algorithm>
#include <utility>

namespace radar::recording {

FrameWriterQueue::FrameWriterQueue(Recorder &recorder, std::size_t capacityBytes)
    : m_recorder(recorder), m_capacity(capacityBytes ? capacityBytes : 1), m_thread([this] { run(); })
{
}

FrameWriterQueue::~FrameWriterQueue() { finish(); }

std::size_t FrameWriterQueue::frameBytes(const Frame &frame)
{
    // capacity(), not size(): what the allocation really holds.
    return sizeof(Frame) + frame.ifCodes.capacity() * sizeof(std::int16_t) +
           frame.spectrumDb.capacity() * sizeof(float);
}

std::size_t FrameWriterQueue::entryBytes(const Entry &entry)
{
    return entry.config ? sizeof(Entry) + entry.config->json.capacity() + entry.config->derivedJson.capacity()
                        : frameBytes(entry.frame);
}

bool FrameWriterQueue::pushConfig(std::uint32_t configId, std::string json, std::string derivedJson)
{
    Entry entry{Frame{}, PendingConfig{configId, std::move(json), std::move(derivedJson)}};
    {
        std::lock_guard lock(m_mutex);
        if (m_failed || m_stop)
            return false;
        // Never dropped: the frames after it need it. A configuration is a few hundred bytes.
        m_bytes += entryBytes(entry);
        m_peakBytes = std::max(m_peakBytes, m_bytes);
        m_frames.push_back(std::move(entry));
    }
    m_ready.notify_one();
    return true;
}

bool FrameWriterQueue::push(Frame frame)
{
    const std::size_t bytes = frameBytes(frame);
    {
        std::lock_guard lock(m_mutex);
        if (m_failed || m_stop)
            return false;
        if (!m_frames.empty() && m_bytes + bytes > m_capacity) {
            ++m_dropped;
            if (!m_trailingFirst)
                m_trailingFirst = frame.seq;
            m_trailingLast = frame.seq;
            return true;
        }
        m_trailingFirst.reset();
        m_trailingLast.reset();
        m_bytes += bytes;
        m_peakBytes = std::max(m_peakBytes, m_bytes);
        m_frames.push_back(Entry{std::move(frame), std::nullopt});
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
        Entry entry = std::move(m_frames.front());
        m_frames.pop_front();
        m_bytes -= entryBytes(entry);
        m_busy = true;
        lock.unlock();
        const bool ok = entry.config ? m_recorder.addConfig(entry.config->configId, entry.config->json, entry.config->derivedJson)
                                     : m_recorder.writeFrame(entry.frame);
        lock.lock();
        m_busy = false;
        if (!ok && entry.config) {
            m_failed = true; // the frames after it could not be recorded
            m_error = m_recorder.lastError();
            m_frames.clear();
            m_bytes = 0;
        } else if (!ok && m_recorder.failed()) {
            m_failed = true;
            m_error = m_recorder.error();
            m_frames.clear();
            m_bytes = 0;
        } else if (!ok) {
            ++m_rejected;
            if (m_error.empty())
                m_error = m_recorder.lastError();
        }
    }
}

// Frames dropped after the last one queued have no later frame whose seq would reveal them;
// without this they would vanish from the recording's loss accounting.
void FrameWriterQueue::recordTrailingDrops()
{
    std::optional<std::uint64_t> first, last;
    {
        std::lock_guard lock(m_mutex);
        if (m_failed || !m_trailingFirst)
            return;
        first = std::exchange(m_trailingFirst, std::nullopt);
        last = std::exchange(m_trailingLast, std::nullopt);
    }
    if (*last >= *first && !m_recorder.addGap(*first, *last)) {
        std::lock_guard lock(m_mutex);
        if (m_error.empty())
            m_error = "cannot record the " + std::to_string(*last - *first + 1) +
                      " frames dropped at the end: " + m_recorder.lastError();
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
    recordTrailingDrops();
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

std::size_t FrameWriterQueue::queuedBytes() const
{
    std::lock_guard lock(m_mutex);
    return m_bytes;
}

std::size_t FrameWriterQueue::peakBytes() const
{
    std::lock_guard lock(m_mutex);
    return m_peakBytes;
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
