#pragma once
// The live map against radar-map's batch map of the same frames: the same grid, every cell's
// occupancy and scanned directions equal, and enough walls that the comparison means something.
#include "mapsnapshot.h"

#include <gtest/gtest.h>

#include <cstddef>

namespace radar::test {

inline void expectSameMap(const mapping::MapSnapshot &live, const mapping::MapSnapshot &batch, std::size_t minOccupied)
{
    EXPECT_EQ(live.measurements, batch.measurements) << "both mapped the same frames";
    ASSERT_EQ(live.width, batch.width);
    ASSERT_EQ(live.height, batch.height);
    ASSERT_EQ(live.originX, batch.originX);
    ASSERT_EQ(live.originY, batch.originY);
    std::size_t differ = 0, occupied = 0;
    for (std::size_t i = 0; i < live.cells(); ++i) {
        differ += live.occupancy[i] != batch.occupancy[i] || live.directions[i] != batch.directions[i];
        occupied += batch.occupancy[i] > 0.65f;
    }
    EXPECT_EQ(differ, 0u) << "of " << live.cells() << " cells";
    EXPECT_GT(occupied, minOccupied) << "the walls are in the map";
}

} // namespace radar::test
