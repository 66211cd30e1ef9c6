#pragma once
// Exports a recording as one HDF5 file that MATLAB's h5read/h5readatt and h5py open directly
// (docs/recording-format.md, "Export"). Datasets have one row per frame:
//   /<shape>/payload   frames x values, int16 ADC codes (IF) or float32 dB (SPECTRUM)
//   /<shape>/seq, /<shape>/t_ns (uint64), /<shape>/config_id (uint32)
//   /<shape>/pose      frames x 4 float32 (x, y, z, heading_deg; NaN when unknown)
//   /<shape>/angles    frames x 3 float32 (sweeper_deg, pan_deg, tilt_deg)
//   /gaps              gaps x 2 uint64 (first and last missed seq)
//   /annotations/{t_ns,kind,text,seq}
// <shape> is e.g. if_288 or spectrum_145. Configuration as attributes: /configs/config_<id>
// carries every CONFigure:ALL? key, its child group "derived" every CONFigure:DERived? key, and
// both JSON texts; a shape group used by a single configuration carries its keys too. The root
// carries the session (idn, software_version, format_version, start_utc, ...).

#include "recordingreader.h"

#include <string>

namespace radar::exporting {

class Hdf5Exporter {
public:
    // Written to a temporary file and renamed at the end: a failed export leaves nothing behind.
    bool run(recording::RecordingReader &reader, const std::string &outPath, std::string &error);
    std::uint64_t framesExported() const { return m_frames; }

private:
    bool writeAll(recording::RecordingReader &reader, long long file, std::string &error);
    std::uint64_t m_frames = 0;
};

} // namespace radar::exporting
