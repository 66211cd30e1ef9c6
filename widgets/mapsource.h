#pragma once
// What the map view reads: the mapping engine behind a small interface, so the view can show a
// live Mapper (MapperSource) or one fixed snapshot (SnapshotSource), and tests can count what
// it asks for. Every call is made from the GUI thread; a live source must be thread-safe
// against its writer (the Mapper is: it locks around each call).

#include "mapper.h"

#include <cstdint>
#include <vector>

namespace radar::widgets {

class MapSource {
public:
    virtual ~MapSource() = default;
    virtual std::uint64_t version() const = 0;
    // Tiles changed after the reader's `version` (0: everything so far) and the map's bounds.
    virtual mapping::MapChanges changesSince(std::uint64_t version) const = 0;
    // The cells of `region`, clipped to the map (Mapper::SnapshotLayers in `layers`).
    virtual mapping::MapSnapshot snapshot(unsigned layers, const mapping::CellBox &region) const = 0;
    // Several regions of one map; a live source answers them from one consistent state.
    virtual std::vector<mapping::MapSnapshot> snapshots(unsigned layers, const std::vector<mapping::CellBox> &regions) const
    {
        std::vector<mapping::MapSnapshot> out;
        out.reserve(regions.size());
        for (const mapping::CellBox &r : regions)
            out.push_back(snapshot(layers, r));
        return out;
    }
    // The whole map with every layer (for export).
    virtual mapping::MapSnapshot whole() const = 0;
    // Poses from index `first` on.
    virtual std::vector<mapping::SensorPose> trajectory(std::size_t first) const = 0;
};

} // namespace radar::widgets
