// Trajectories (waypoints linear in time, heading unwrapped, mount and sweeper) and mover paths.

#include "moverpath.h"
#include "simtestsupport.h"
#include "simulator.h"
#include "trajectory.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace radar::sim;

namespace {

Simulator entranceHall()
{
    Scene s;
    std::string error;
    EXPECT_TRUE(loadSceneFile(test::projectScene("entrance-hall.json"), s, error)) << error;
    return Simulator(s);
}

} // namespace

TEST(Trajectory, InterpolatesPositionAndHeadingLinearlyInTime)
{
    const Simulator sim = entranceHall();
    ASSERT_TRUE(sim.hasTrajectory());
    EXPECT_DOUBLE_EQ(sim.trajectoryDuration(), 58.0);
    SensorState base;
    base.z = 1.0;
    base.panDeg = 5.0;
    const SensorState a = sim.trajectoryState(10.0, base);
    EXPECT_NEAR(a.x, 2.0 + 10.0 * 10.0 / 20.0, 1e-12);
    EXPECT_NEAR(a.y, 1.5, 1e-12);
    EXPECT_NEAR(a.headingDeg, 0.0 + 90.0, 1e-12); // robot heading + mount_deg
    EXPECT_DOUBLE_EQ(a.panDeg, 5.0);               // what the trajectory does not set comes from base
    EXPECT_DOUBLE_EQ(a.z, 1.0);
    // Heading in the numbers given: 360 -> 540 is half a turn more, not a wrap back.
    const SensorState b = sim.trajectoryState(35.0, base);
    EXPECT_NEAR(b.headingDeg, 360.0 + 180.0 * 3.0 / 6.0 + 90.0, 1e-9);
    const SensorState c = sim.trajectoryState(48.0, base);
    EXPECT_NEAR(c.x, 12.0 - 10.0 * 10.0 / 20.0, 1e-9);
}

TEST(Trajectory, ClampsBeforeStartAndAfterEnd)
{
    const Simulator sim = entranceHall();
    const SensorState before = sim.trajectoryState(-5.0, {});
    EXPECT_DOUBLE_EQ(before.x, 2.0);
    const SensorState after = sim.trajectoryState(100.0, {});
    EXPECT_DOUBLE_EQ(after.x, 2.0);
    EXPECT_DOUBLE_EQ(after.headingDeg, 540.0 + 90.0);
}

TEST(Trajectory, SweeperIsSinusoidal)
{
    Trajectory t;
    t.waypoints.push_back({0, 0, 0, 0});
    t.sweeper = std::array<double, 2>{70.0, 6.0};
    EXPECT_NEAR(sweeperAngle(t, 1.5), 70.0, 1e-9);
    EXPECT_NEAR(sweeperAngle(t, 4.5), -70.0, 1e-9);
    EXPECT_NEAR(sweeperAngle(t, 1.0), 70.0 * std::sin(2.0 * kPi / 6.0), 1e-9);
    Scene s = test::emptyScene();
    s.trajectory = t;
    const Simulator sim(s);
    EXPECT_NEAR(sim.trajectoryState(1.5, {}).sweeperDeg, 70.0, 1e-9);
}

TEST(Trajectory, WithoutOneTheBaseStateIsKept)
{
    const Simulator sim(test::emptyScene());
    SensorState base;
    base.x = 3;
    base.headingDeg = 12;
    EXPECT_FALSE(sim.hasTrajectory());
    EXPECT_DOUBLE_EQ(sim.trajectoryState(5.0, base).x, 3.0);
    EXPECT_DOUBLE_EQ(sim.trajectoryState(5.0, base).headingDeg, 12.0);
}

TEST(MoverPath, LoopWalksBackAndForthAndNonLoopStops)
{
    Mover m;
    m.path = {{0.0, 0.0}, {10.0, 0.0}};
    m.speedMps = 2.0;
    m.loop = true;
    EXPECT_NEAR(moverState(m, 2.0).position.x, 4.0, 1e-12);
    EXPECT_NEAR(moverState(m, 2.0).velocity.x, 2.0, 1e-12);
    EXPECT_NEAR(moverState(m, 7.0).position.x, 6.0, 1e-12); // on the way back
    EXPECT_NEAR(moverState(m, 7.0).velocity.x, -2.0, 1e-12);
    EXPECT_NEAR(moverState(m, 12.0).position.x, 4.0, 1e-12); // second lap
    m.loop = false;
    EXPECT_NEAR(moverState(m, 7.0).position.x, 10.0, 1e-12);
    EXPECT_NEAR(moverState(m, 7.0).velocity.norm(), 0.0, 1e-12);
}
