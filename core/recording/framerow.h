#pragma once
// The frames table's column list and the decoding of one row into a radar::Frame, shared by the
// RecordingReader and the FrameCursor so both apply the same checks.

#include "sqlitestatement.h"

#include "frame.h"

#include <string>

namespace radar::recording {

// Columns 0..13 in this order: the SELECT every frame read uses.
inline constexpr const char *kFrameColumns =
    "idx, seq, t_ns, kind, config_id, x, y, z, heading_deg, sweeper_deg, pan_deg, tilt_deg, count, payload";

// Fills `frame` from the current row; false with a message naming the frame when the row is
// damaged (unknown kind, payload not matching count).
bool frameFromRow(const SqliteStatement &row, Frame &frame, std::string &error);

} // namespace radar::recording
