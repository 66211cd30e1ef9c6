#pragma once
// Decouples receiving frames from writing them: push() hands a frame to a writer thread that
// feeds the Recorder, so a slow moment on the disk (a commit's fsync, a WAL checkpoint) never
// stalls the network loop and the server's ring keeps being drained. The queue is bounded;
// a frame that does not fit is dropped and shows up as a gap (its seq is missing), exactly
// like a frame lost on the wire. Used by radar-record; the GUI's record button can use it the
// same way.

#include "recorder.h"

#include "frame.h"

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <thread>

namespace radar::recording {

class FrameWriterQueue {
public:
    // The recorder must outlive the queue; capacity in frames.
    explicit FrameWriterQueue(Recorder &recorder, std::size_t capacity = 65536);
    ~FrameWriterQueue();
    FrameWriterQueue(const FrameWriterQueue &) = delete;
    FrameWriterQueue &operator=(const FrameWriterQueue &) = delete;

    // false once writing has failed (error() says why); a full queue drops the frame, not false.
    bool push(Frame frame);
    // Waits until every queued frame is written and stops the thread. Idempotent.
    bool finish();

    std::uint64_t dropped() const;      // frames dropped because the queue was full
    std::uint64_t queued() const;       // frames waiting now
    std::uint64_t rejected() const;     // frames the recorder refused as bad input
    bool failed() const;
    std::string error() const;

private:
    void run();

    Recorder &m_recorder;
    std::size_t m_capacity;
    mutable std::mutex m_mutex;
    std::condition_variable m_ready;
    std::deque<Frame> m_frames;
    bool m_stop = false, m_failed = false, m_busy = false;
    std::string m_error;
    std::uint64_t m_dropped = 0, m_rejected = 0;
    std::thread m_thread;
};

} // namespace radar::recording
