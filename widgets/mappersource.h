#pragma once
// A live mapping engine as the map view's source. The Mapper may be integrating in a worker
// thread meanwhile: each call takes its lock once and copies only what was asked for.

#include "mapsource.h"

#include <memory>

namespace radar::widgets {

class MapperSource : public MapSource {
public:
    explicit MapperSource(std::shared_ptr<const mapping::Mapper> mapper) : m_mapper(std::move(mapper)) {}

    std::uint64_t version() const override { return m_mapper->version(); }
    mapping::MapChanges changesSince(std::uint64_t version) const override { return m_mapper->changesSince(version); }
    mapping::MapSnapshot snapshot(unsigned layers, const mapping::CellBox &region) const override
    {
        return m_mapper->snapshot(layers, region);
    }
    std::vector<mapping::MapSnapshot> snapshots(unsigned layers, const std::vector<mapping::CellBox> &regions) const override
    {
        return m_mapper->snapshots(layers, regions);
    }
    mapping::MapSnapshot whole() const override { return m_mapper->snapshot(); }
    std::vector<mapping::SensorPose> trajectory(std::size_t first) const override { return m_mapper->trajectory(first); }

private:
    std::shared_ptr<const mapping::Mapper> m_mapper;
};

} // namespace radar::widgets
