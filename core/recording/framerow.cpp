#include "framerow.h"

#include "framecodec.h"

namespace radar::recording {

bool frameFromRow(const SqliteStatement &row, Frame &frame, std::string &error)
{
    const std::int64_t idx = row.columnInt(0);
    const std::int64_t kind = row.columnInt(3);
    const std::string where = "frame " + std::to_string(idx) + " (seq " + std::to_string(row.columnInt(1)) + ")";
    if (kind != 0 && kind != 1) {
        error = where + " has unknown kind " + std::to_string(kind) + " (allowed: 0 IF, 1 SPECTRUM)";
        return false;
    }
    frame.seq = static_cast<std::uint64_t>(row.columnInt(1));
    frame.tNs = static_cast<std::uint64_t>(row.columnInt(2));
    frame.kind = static_cast<FrameKind>(kind);
    frame.configId = static_cast<std::uint32_t>(row.columnInt(4));
    frame.pose.x = static_cast<float>(row.columnDouble(5));
    frame.pose.y = static_cast<float>(row.columnDouble(6));
    frame.pose.z = static_cast<float>(row.columnDouble(7));
    frame.pose.headingDeg = static_cast<float>(row.columnDouble(8));
    // A device without an angle sends 0 (protocol.md); NULL is an angle that was unknown (NaN
    // on the frame) and reads back as NaN, whoever wrote it, so it is never mistaken for 0 deg.
    frame.sweeperDeg = static_cast<float>(row.columnDouble(9));
    frame.panDeg = static_cast<float>(row.columnDouble(10));
    frame.tiltDeg = static_cast<float>(row.columnDouble(11));
    std::string payloadError;
    if (!decodePayload(row.columnBlob(13), frame, payloadError)) {
        error = where + " is damaged: " + payloadError;
        return false;
    }
    if (frame.count() != static_cast<std::uint64_t>(row.columnInt(12))) {
        error = where + " is damaged: its count says " + std::to_string(row.columnInt(12)) +
                " values but the payload holds " + std::to_string(frame.count());
        return false;
    }
    return true;
}

} // namespace radar::recording
