#pragma once
// Exports a recording's range profiles as CSV: one row per frame,
//   seq,t_ns,kind,config_id,x,y,z,heading_deg,sweeper_deg,pan_deg,tilt_deg,bin_m,db_0,db_1,...
// db_i is the level of bin i (range i * bin_m) in dBFS: IF frames are processed with core's
// SpectrumPipeline (IfProcessor) for the frame's own configuration (window, padding and ramps as recorded);
// spectrum frames are written as recorded. Rows of configurations with fewer bins leave the
// remaining columns empty. Unknown pose values are empty fields.

#include "recordingreader.h"

#include <string>

namespace radar::exporting {

class CsvExporter {
public:
    // Written to a temporary file and renamed at the end: a failed export leaves nothing behind.
    bool run(recording::RecordingReader &reader, const std::string &outPath, std::string &error);
    std::uint64_t framesExported() const { return m_frames; }

private:
    std::uint64_t m_frames = 0;
};

} // namespace radar::exporting
