#pragma once
// One fixed map (for example a finished drive, or a test's hand-made cells) as the map view's
// source: everything is "changed" once, then nothing.

#include "mapsource.h"

#include <memory>

namespace radar::widgets {

class SnapshotSource : public MapSource {
public:
    static constexpr int kTileCells = 64;

    explicit SnapshotSource(std::shared_ptr<const mapping::MapSnapshot> snapshot);

    std::uint64_t version() const override { return 1; }
    mapping::MapChanges changesSince(std::uint64_t version) const override;
    mapping::MapSnapshot snapshot(unsigned layers, const mapping::CellBox &region) const override;
    mapping::MapSnapshot whole() const override { return *m_snapshot; }
    std::vector<mapping::SensorPose> trajectory(std::size_t first) const override;

private:
    std::shared_ptr<const mapping::MapSnapshot> m_snapshot;
};

} // namespace radar::widgets
