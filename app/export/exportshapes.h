#pragma once
// Names and lookups shared by the array exporters (NumPy, HDF5): one array per payload shape,
// named after the kind and the value count, e.g. "if_288" or "spectrum_145".

#include "recordingreader.h"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace radar::exporting {

inline std::string shapeName(FrameKind kind, std::uint32_t count)
{
    return (kind == FrameKind::If ? "if_" : "spectrum_") + std::to_string(count);
}

// (kind, count) -> index into the shapes vector.
inline std::map<std::uint64_t, std::size_t> shapeIndex(const std::vector<recording::RecordingReader::Shape> &shapes)
{
    std::map<std::uint64_t, std::size_t> index;
    for (std::size_t i = 0; i < shapes.size(); ++i)
        index[(static_cast<std::uint64_t>(shapes[i].kind) << 32) | shapes[i].count] = i;
    return index;
}

inline std::uint64_t shapeKey(const Frame &frame)
{
    return (static_cast<std::uint64_t>(frame.kind) << 32) | frame.count();
}

} // namespace radar::exporting
