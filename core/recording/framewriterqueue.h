#pragma once
// Decouples receiving frames from writing them: push() hands a frame to a writer thread that
// feeds the Recorder, so a slow moment on the disk (a commit's fsync, a WAL checkpoint) never
// stalls the network loop and the server's ring keeps being drained. The queue is bounded in
// bytes, not frames (a frame is 600 bytes or 130 KB depending on its configuration, so a count
// bounds nothing): a frame that does not fit is dropped, counted, and shows up in the recording
// as a gap (its seq is missing), exactly like a frame lost on the wire; drops after the last
// written frame are recorded as a gap by finish(). A writer that keeps up loses nothing. Used by
// radar-record; the GUI's record button can use it the same way.

#include "recorder.h"

#include "frame.h"

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace radar::recording {

class FrameWriterQueue {
public:
    static constexpr std::size_t kDefaultCapacityBytes = 64u << 20; // about 1 s of 64 KB frames at 1 kHz

    // The recorder must outlive the queue. capacityBytes bounds what waiting frames hold (see
    // frameBytes()); one frame larger than the whole capacity is still taken when the queue is
    // empty, so a huge configuration records slowly instead of not at all.
    explicit FrameWriterQueue(Recorder &recorder, std::size_t capacityBytes = kDefaultCapacityBytes);
    ~FrameWriterQueue();
    FrameWriterQueue(const FrameWriterQueue &) = delete;
    FrameWriterQueue &operator=(const FrameWriterQueue &) = delete;

    // false once writing has failed (error() says why); a full queue drops the frame, not false.
    // Frames are expected in increasing seq, as the recorder wants them.
    bool push(Frame frame);
    // Queues a configuration, written before every frame pushed after it, so the caller never
    // touches the database: a commit holds the recorder for as long as the disk takes (seconds
    // on a busy one), and a fetch loop waiting that long falls behind the server's ring.
    // false once writing has failed; a configuration the recorder refuses fails the queue.
    bool pushConfig(std::uint32_t configId, std::string json, std::string derivedJson);
    // Waits until every queued frame is written, records trailing drops as a gap and stops the
    // thread. Idempotent.
    bool finish();

    // The memory a queued frame holds: the Frame itself and its payload's allocation.
    static std::size_t frameBytes(const Frame &frame);

    std::size_t capacityBytes() const { return m_capacity; }
    std::uint64_t dropped() const;      // frames dropped because the queue was full
    std::uint64_t queued() const;       // frames waiting now, and the one being written
    std::size_t queuedBytes() const;    // bytes the waiting frames hold (at most capacityBytes())
    std::size_t peakBytes() const;      // the most queuedBytes() ever was
    std::uint64_t rejected() const;     // frames the recorder refused as bad input
    bool failed() const;
    std::string error() const;

private:
    struct PendingConfig {
        std::uint32_t configId = 0;
        std::string json, derivedJson;
    };
    struct Entry {
        Frame frame;
        std::optional<PendingConfig> config; // set: this entry is a configuration, not a frame
    };
    void run();
    void recordTrailingDrops();
    static std::size_t entryBytes(const Entry &entry);

    Recorder &m_recorder;
    std::size_t m_capacity;
    mutable std::mutex m_mutex;
    std::condition_variable m_ready;
    std::deque<Entry> m_frames;
    std::size_t m_bytes = 0, m_peakBytes = 0;
    bool m_stop = false, m_failed = false, m_busy = false;
    std::string m_error;
    std::uint64_t m_dropped = 0, m_rejected = 0;
    // Drops since the last frame taken into the queue: no later frame shows them as a gap.
    std::optional<std::uint64_t> m_trailingFirst, m_trailingLast;
    std::thread m_thread;
};

} // namespace radar::recording
