#pragma once
// The mapping engine's one interface: the thesis' algorithm (RadarMapper) and the plain
// log-odds Bayes filter baseline (LogOddsMapper) behind it. Thread-safe for one writer and any
// number of readers: integrate() and snapshot() serialise on one mutex, so a reader always
// gets a map after a whole number of measurements. Readers waiting for the lock go before the
// writer's next measurement.

#include "beamiterator.h"
#include "mapgrid.h"
#include "mappingparams.h"
#include "mapsnapshot.h"
#include "measurement.h"
#include "profileinterpreter.h"
#include "tilelog.h"

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

namespace radar::mapping {

enum class Algorithm { Radar, LogOdds, Focused };
std::optional<Algorithm> parseAlgorithm(std::string_view name); // "radar", "logodds", "focused"
std::string_view toString(Algorithm a);

class Mapper {
public:
    enum SnapshotLayers : unsigned { Occupancy = 1, Directions = 2, Normals = 4, Bounds = 8, Trajectory = 16, All = 31 };

    virtual ~Mapper() = default;
    virtual Algorithm algorithm() const = 0;

    // Interprets and integrates one measurement. A bad measurement (non-finite pose or values,
    // no bin size) changes nothing: returns false and `error` says what was wrong.
    bool integrate(const Measurement &m, std::string &error);

    MapSnapshot snapshot(unsigned layers = All) const;
    // Only the world cells of `region` (clipped to the map; empty when they do not overlap):
    // what a live view of a large map copies per repaint.
    MapSnapshot snapshot(unsigned layers, const CellBox &region) const;
    // Several regions from one and the same map (one lock for all: a live view's changed tiles).
    std::vector<MapSnapshot> snapshots(unsigned layers, const std::vector<CellBox> &regions) const;
    std::uint64_t measurementCount() const { return m_count.load(); }
    std::uint64_t version() const { return m_version.load(); } // cheap change check for a live view
    // The tiles changed after a reader's `version` (0: everything mapped so far), so a live view
    // copies and redraws only those.
    MapChanges changesSince(std::uint64_t version) const;
    // The integrated poses from index `first` on: a live view's trail grows without copying it all.
    std::vector<SensorPose> trajectory(std::size_t first) const;
    const MappingParams &params() const { return m_params; }
    std::size_t bytesPerCell() const { return m_grid.bytesPerCell(); }
    std::size_t cellCount() const;

protected:
    Mapper(const MappingParams &params, unsigned gridLayers, float initialOccupancy);
    // Called with the raw measurement just before update() (the focused algorithm keeps views).
    virtual void prepare(const Measurement &) {}
    // The world cells a measurement may touch (the grid grows to hold them first).
    virtual CellBox coverage(const BeamShape &beam) const { return beamBox(beam, m_params.resolutionM); }
    virtual void update(const ProfileInterpreter &profile, const BeamShape &beam) = 0;
    // Fills the layers for the snapshot's region (origin, width, height already set).
    virtual void fillLayers(MapSnapshot &s, unsigned layers) const = 0;

    template <typename T, typename U, typename F>
    void copyRegion(const std::vector<T> &src, std::vector<U> &dst, const MapSnapshot &s, F convert) const
    {
        dst.resize(s.cells());
        for (int row = 0; row < s.height; ++row) {
            const std::size_t from = m_grid.index(s.originX, s.originY + row);
            U *out = dst.data() + static_cast<std::size_t>(row) * s.width;
            for (int col = 0; col < s.width; ++col)
                out[col] = convert(src[from + col]);
        }
    }

    MappingParams m_params;
    MapGrid m_grid;

private:
    MapSnapshot snapshotLocked(unsigned layers, const CellBox &region) const;

    // A reader's hold on m_mutex, announced in m_readersWaiting while it waits.
    class ReadLock {
    public:
        explicit ReadLock(const Mapper &m);
        ~ReadLock();
        ReadLock(const ReadLock &) = delete;
        ReadLock &operator=(const ReadLock &) = delete;

    private:
        const Mapper &m_mapper;
    };

    void letWaitingReadersFirst() const;

    mutable std::mutex m_mutex;
    mutable std::atomic<int> m_readersWaiting{0};
    mutable std::atomic<std::uint64_t> m_readsServed{0};
    ProfileInterpreter m_interpreter;
    std::vector<SensorPose> m_trajectory;
    TileLog m_tiles;
    std::atomic<std::uint64_t> m_count{0};
    std::atomic<std::uint64_t> m_version{0};
};

// Throws std::invalid_argument with validate()'s sentence for unusable parameters.
std::unique_ptr<Mapper> makeMapper(Algorithm algorithm, const MappingParams &params);

} // namespace radar::mapping
