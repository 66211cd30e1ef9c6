#pragma once
// How a Recorder batches and protects what it writes.

#include <chrono>
#include <cstddef>
#include <cstdint>

namespace radar::recording {

struct RecorderOptions {
    // Pending frames are committed at least this often (the format promises at most 1 s), and
    // sooner once commitFrames are pending. Batches are what make 20,000 frames/s possible.
    std::chrono::milliseconds commitInterval{250};
    std::size_t commitFrames = 4096;
    // A thread commits pending data when the interval has passed even if no frame arrives, so a
    // source that goes quiet never leaves frames uncommitted for long.
    bool backgroundCommit = true;
    // synchronous=FULL: a commit is on the disk when it returns (survives a power cut as well as
    // a killed process). NORMAL survives a killed process; a power cut may lose the last commits.
    bool fullSync = true;
    // Insert a gap row when a frame's seq skips values.
    bool detectGaps = true;
    // Log pose and device-angle changes seen on frames into poses / device_angles.
    bool trackFrameChanges = true;
    // > 0: the file may not grow beyond this many pages (SQLite max_page_count). For tests and
    // for users who want a hard size cap; hitting it behaves exactly like a full disk.
    std::int64_t maxPageCount = 0;
};

} // namespace radar::recording
