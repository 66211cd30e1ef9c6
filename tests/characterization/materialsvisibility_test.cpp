// The materials and visibility procedures' steps with a scripted instrument: the reference
// first, samples by SIMulation:SAMPle or by hand; the sensor on the circle around the spot.

#include "materialsprocedure.h"
#include "materialsrule.h"
#include "reportjson.h"
#include "scriptedinstrument.h"
#include "visibilityprocedure.h"

#include "derivedparams.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace radar;
using namespace radar::characterization;
using namespace radar::characterization::test;

namespace {

void runToEnd(Procedure &p)
{
    for (int i = 0; i < 100000 && !p.finished(); ++i)
        p.step();
}

// Reflector at 5 m (-20 dB), sample at 3 m; glass takes 2.688 dB and reflects -2.768 dB.
std::vector<float> benchSpectrum(const DeviceState &s)
{
    const DerivedParams d = derive(RadarConfig{});
    const auto [lo, hi] = reflectorBins(d);
    std::vector<float> db(static_cast<std::size_t>(d.binCount), -70.0f);
    const auto r = static_cast<std::size_t>((lo + hi) / 2), k = static_cast<std::size_t>(sampleBin(d));
    db[r] = s.sample == "glass" ? -22.688f : -20.0f;
    db[k] = s.sample == "glass" ? -22.768f : -26.0f;
    return db;
}

} // namespace

TEST(MaterialsProcedure, ReferenceFirstThenSamplesBySimulation)
{
    ScriptedInstrument inst;
    inst.spectrum = benchSpectrum;
    inst.info.isSimulator = inst.info.autoHandSteps = true;
    MaterialsParams p;
    p.samples = {"glass", "brick"};
    p.perSample = 3;
    MaterialsProcedure m(inst, p);
    m.start();
    runToEnd(m);
    ASSERT_EQ(m.state(), ProcedureState::Done) << m.failureReason();
    ASSERT_EQ(inst.log.size(), 1u + 3u * 2u);
    EXPECT_EQ(inst.log[1].kind, Request::Kind::SetSample);
    EXPECT_EQ(inst.log[1].sample, "NONE");
    EXPECT_EQ(inst.log[3].sample, "glass");
    EXPECT_EQ(inst.log[5].sample, "brick");
    const nlohmann::json j = m.reportJson("m");
    EXPECT_EQ(j["procedure"], "materials");
    EXPECT_NEAR(j["reference_db"].get<double>(), -20.0, 1e-5);
    ASSERT_EQ(j["samples"].size(), 2u);
    EXPECT_EQ(j["samples"][0]["name"], "glass");
    EXPECT_NEAR(j["samples"][0]["transmittance_db"].get<double>(), -2.688, 1e-5);
    EXPECT_NEAR(j["samples"][0]["reflectivity_db"].get<double>(), -2.768, 1e-5);
    EXPECT_NEAR(j["samples"][1]["transmittance_db"].get<double>(), 0.0, 1e-5); // the script knows no brick
}

TEST(MaterialsProcedure, ByHandWithoutTheSimulator)
{
    ScriptedInstrument inst;
    inst.spectrum = benchSpectrum;
    MaterialsParams p;
    p.samples = {"glass"};
    MaterialsProcedure m(inst, p);
    m.start();
    runToEnd(m);
    ASSERT_EQ(m.state(), ProcedureState::Done);
    EXPECT_EQ(inst.log[1].kind, Request::Kind::HandStep);
    EXPECT_NE(inst.log[1].instruction.find("out of the beam"), std::string::npos);
    EXPECT_NE(inst.log[3].instruction.find("glass"), std::string::npos);
}

TEST(VisibilityProcedure, SensorOnTheCircleAimedAtTheSpot)
{
    ScriptedInstrument inst;
    inst.info.isSimulator = inst.info.autoHandSteps = true;
    inst.info.startPose = {1.0f, 2.0f, 1.3f, 90.0f};
    const DerivedParams d = derive(RadarConfig{});
    // A surface 2 m ahead whose echo falls off with the angle (Gaussian, 26 deg).
    inst.spectrum = [&](const DeviceState &s) {
        const double a = s.headingDeg - 90.0, u = 2.0 * a / 26.0;
        return targetSpectrum(d.binCount, d.binOfRange(2.0), -20.0 - 3.0103 * u * u);
    };
    VisibilityParams p;
    p.material = "brick";
    p.angles = {-40, 40, 1};
    p.perAngle = 1;
    VisibilityProcedure v(inst, p);
    v.start();
    runToEnd(v);
    ASSERT_EQ(v.state(), ProcedureState::Done) << v.failureReason();
    int placements = 0;
    for (const Request &r : inst.log) {
        if (r.kind != Request::Kind::PlaceSensor)
            continue;
        ++placements;
        // 2 m from the spot (1, 4) and facing it.
        const double dx = 1.0 - r.x, dy = 4.0 - r.y;
        EXPECT_NEAR(std::hypot(dx, dy), 2.0, 1e-9);
        EXPECT_NEAR(std::atan2(dy, dx) * 180.0 / 3.14159265358979323846, r.headingDeg, 1e-9);
    }
    EXPECT_EQ(placements, 81);
    const nlohmann::json j = v.reportJson("v");
    for (const char *key : {"angles", "visibility_deg", "diffuse_db"})
        EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_NEAR(j["visibility_deg"].get<double>(), 26.0, 0.05);
}
