#pragma once
// Exports a recording as NumPy arrays into a directory (docs/recording-format.md, "Export"):
// per payload shape S (e.g. if_288) S.npy (frames x values, int16 codes or float32 dB),
// S_seq.npy, S_t_ns.npy (uint64), S_config_id.npy (uint32), S_pose.npy (frames x 4 float32:
// x, y, z, heading_deg; NaN when unknown), S_angles.npy (frames x 3 float32: sweeper, pan,
// tilt); gaps.npy (gaps x 2 uint64: first and last missed seq); configs.json and session.json.

#include "recordingreader.h"

#include <string>

namespace radar::exporting {

class NpyExporter {
public:
    // Files are written under temporary names and renamed at the end: a failed export leaves
    // no half-written array behind.
    bool run(recording::RecordingReader &reader, const std::string &outDir, std::string &error);
    std::uint64_t framesExported() const { return m_frames; }

private:
    std::uint64_t m_frames = 0;
};

} // namespace radar::exporting
