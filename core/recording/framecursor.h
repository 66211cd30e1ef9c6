#pragma once
// Sequential reading of a recording's frames from a start index: one prepared statement
// stepped row by row, the fast path of replay and export (no per-frame lookup).

#include "sqlitestatement.h"

#include "frame.h"

#include <cstdint>
#include <string>

struct sqlite3;

namespace radar::recording {

class FrameCursor {
public:
    FrameCursor() = default;
    // The connection must outlive the cursor (RecordingReader::cursor() hands them out).
    FrameCursor(sqlite3 *db, std::uint64_t fromIndex);

    // Next frame in recording order; false at the end (error empty) or on a damaged or unreadable
    // row (error says which).
    bool next(Frame &frame, std::string &error);
    // Index of the frame the next call returns.
    std::uint64_t index() const { return m_index; }

private:
    sqlite3 *m_db = nullptr;
    SqliteStatement m_stmt;
    std::uint64_t m_index = 0;
};

} // namespace radar::recording
