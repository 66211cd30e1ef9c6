// The four procedures end to end against the in-process simulator (core/sim), through a small
// Instrument that does what lambda-radard's sim backend does with PTU:PAN, STAGe:POSition,
// SIMulation:SENSor and SIMulation:SAMPle. Each must give back what the scene was built with.

#include "beamprocedure.h"
#include "materialsprocedure.h"
#include "rangeprocedure.h"
#include "visibilityprocedure.h"

#include "configjson.h"
#include "ifprocessor.h"
#include "scene.h"
#include "simulator.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace radar;
using namespace radar::characterization;

namespace {

class SimInstrument : public Instrument {
public:
    SimInstrument(const sim::Scene &scene, const RadarConfig &config)
        : m_config(config), m_derived(derive(config)), m_processor(config)
    {
        m_sim.emplace(scene);
        m_state = m_sim->initialState();
    }
    SimInstrument(const std::string &sceneFile, const RadarConfig &config) : SimInstrument(load(sceneFile), config) {}

    static sim::Scene load(const std::string &sceneFile)
    {
        sim::Scene scene;
        std::string error;
        EXPECT_TRUE(sim::loadSceneFile(std::string(RADAR_SOURCE_DIR) + "/resources/scenes/" + sceneFile, scene, error)) << error;
        return scene;
    }

    void begin(const Request &r) override
    {
        m_reply = {};
        m_reply.status = Reply::Status::Done;
        switch (r.kind) {
        case Request::Kind::Probe: probe(); break;
        case Request::Kind::Collect: collect(r.count); break;
        case Request::Kind::MovePanTilt: m_state.panDeg = r.panDeg, m_state.tiltDeg = r.tiltDeg; break;
        case Request::Kind::MoveStage:
            if (r.stageM < 0 || r.stageM > 2.0)
                refuse("STAG:POS " + std::to_string(r.stageM) + " is beyond the stage's travel 0-2 m");
            else
                m_state.stageM = r.stageM;
            break;
        case Request::Kind::PlaceSensor:
            m_state.x = r.x, m_state.y = r.y, m_state.z = r.z, m_state.headingDeg = r.headingDeg;
            break;
        case Request::Kind::SetSample:
            if (r.sample == "NONE")
                m_state.sampleMaterial.reset();
            else
                m_state.sampleMaterial = r.sample;
            break;
        case Request::Kind::HandStep:
            m_reply.status = Reply::Status::Cancelled;
            m_reply.reason = "nobody is there to do it";
            break;
        }
    }

    Reply::Status poll(Reply &reply) override
    {
        reply = std::move(m_reply);
        return reply.status;
    }

    const sim::Scene &scene() const { return m_sim->scene(); }

private:
    void refuse(const std::string &why)
    {
        m_reply.status = Reply::Status::Refused;
        m_reply.reason = why;
    }

    void probe()
    {
        InstrumentInfo &i = m_reply.info;
        i.idn = "IGEP,Lambda-SIM,0,test";
        i.config = m_config;
        i.configJson = toJson(m_config).dump();
        i.hasPanTilt = i.hasStage = i.isSimulator = i.autoHandSteps = true;
        i.stageMinM = 0.0;
        i.stageMaxM = 2.0;
        i.startPose = {static_cast<float>(m_state.x), static_cast<float>(m_state.y), static_cast<float>(m_state.z),
                       static_cast<float>(m_state.headingDeg)};
    }

    void collect(int count)
    {
        for (int n = 0; n < count; ++n) {
            m_sim->acquire(m_config, m_derived, m_t, m_state, m_codes);
            m_t += m_derived.framePeriodS;
            Frame f;
            f.seq = ++m_seq;
            f.kind = FrameKind::Spectrum;
            f.panDeg = static_cast<float>(m_state.panDeg);
            f.tiltDeg = static_cast<float>(m_state.tiltDeg);
            f.spectrumDb = m_processor.process(m_codes).db;
            m_reply.frames.push_back(std::move(f));
        }
    }

    RadarConfig m_config;
    DerivedParams m_derived;
    IfProcessor m_processor;
    std::optional<sim::Simulator> m_sim;
    sim::SensorState m_state;
    std::vector<std::int16_t> m_codes;
    double m_t = 0;
    std::uint64_t m_seq = 0;
    Reply m_reply;
};

void runToEnd(Procedure &p)
{
    ASSERT_TRUE(p.start());
    for (int i = 0; i < 1000000 && !p.finished(); ++i)
        p.step();
    ASSERT_EQ(p.state(), ProcedureState::Done) << p.failureReason();
}

// A scene built here, so the test needs no file but the shipped beam and materials scenes.
sim::Scene emptyScene(std::uint64_t seed)
{
    sim::Scene s;
    s.name = "test";
    s.seed = seed;
    s.materials = sim::builtinMaterials();
    return s;
}

RadarConfig perRamp()
{
    RadarConfig c;
    c.processing.ramps = RampProcessing::PerRamp;
    c.processing.window = WindowKind::Hann;
    c.processing.padding = 4;
    return c;
}

} // namespace

TEST(EndToEnd, BeamHorizontalCrossSectionGivesTheScenesWidth)
{
    SimInstrument inst("beam-roof.json", RadarConfig{});
    BeamParams p; // cli.md's defaults: -40:40:1, 10 per node
    p.tilt = {0, 0, 1};
    BeamProcedure beam(inst, p);
    runToEnd(beam);
    const BeamReport r = beam.report();
    ASSERT_TRUE(r.horizontal);
    EXPECT_NEAR(r.reflectorM, 4.0, 0.35);
    const double want = inst.scene().sensor.azimuthHpbwDeg;
    EXPECT_NEAR(r.horizontal->widthDeg, want, 1.0);
    ASSERT_TRUE(r.horizontal->fit.ok);
    EXPECT_NEAR(r.horizontal->fit.widthDeg, want, 1.0);
    EXPECT_NEAR(r.horizontal->peakDeg, 0.0, 1.0);
    EXPECT_TRUE(r.horizontal->sidelobes.empty()); // the thesis: "no sidelobes appear"
    RecordProperty("horizontal_width_deg", std::to_string(r.horizontal->widthDeg));
}

TEST(EndToEnd, BeamVerticalCrossSectionShowsTheLambdaSidelobes)
{
    SimInstrument inst("beam-roof.json", RadarConfig{});
    BeamParams p;
    p.pan = {0, 0, 1};
    BeamProcedure beam(inst, p);
    runToEnd(beam);
    const BeamReport r = beam.report();
    ASSERT_TRUE(r.vertical);
    // Thesis 6.1.1: first sidelobes about -1 dB, second -4 to -5 dB, one of each either side.
    int first = 0, second = 0;
    for (const Sidelobe &s : r.vertical->sidelobes) {
        if (std::abs(s.levelDb + 1.0) < 0.5 && std::abs(s.angleDeg) > 8 && std::abs(s.angleDeg) < 22)
            ++first;
        if (std::abs(s.levelDb + 4.5) < 0.5 && std::abs(s.angleDeg) > 18 && std::abs(s.angleDeg) < 34)
            ++second;
    }
    EXPECT_EQ(first, 2);
    EXPECT_EQ(second, 2);
    EXPECT_EQ(r.vertical->sidelobes.size(), 4u);
}

TEST(EndToEnd, RangeAccuracyRefinedBelowTwoCentimetres)
{
    sim::Scene rail = emptyScene(7);
    rail.reflectors.push_back({{6.0, 0.0, 1.3}, 10.0});
    SimInstrument inst(rail, perRamp());
    RangeParams p;
    p.targetDistanceM = 6.0;
    p.trueRange = {1.0, 5.5, 0.05};
    p.perStep = 5;
    RangeProcedure range(inst, p);
    runToEnd(range);
    const RangeReport r = range.report();
    EXPECT_GT(r.refinedError.n, 400);
    EXPECT_LT(r.refinedError.stdM, 0.02);
    EXPECT_LT(std::abs(r.refinedError.meanM), 0.02);
    EXPECT_LT(r.refinedError.rmsM, r.error.rmsM); // the refined estimator beats the maximum
    ASSERT_TRUE(r.fit.ok);
    EXPECT_NEAR(r.fit.scale, 1.0, 0.01);
    EXPECT_NEAR(r.fit.offsetM, 0.0, 0.03);
    RecordProperty("refined_std_m", std::to_string(r.refinedError.stdM));
    RecordProperty("max_bin_std_m", std::to_string(r.error.stdM));
}

TEST(EndToEnd, MaterialsGiveBackTheTable)
{
    // Per ramp (the default) and the thesis' whole capture: the simulator is calibrated for
    // each, by the library's own rules.
    RadarConfig whole;
    whole.processing.ramps = RampProcessing::WholeCapture;
    for (const RadarConfig &config : {perRamp(), whole}) {
        SimInstrument inst("materials-bench.json", config);
        MaterialsParams p;
        p.samples = builtinSamples();
        MaterialsProcedure m(inst, p);
        runToEnd(m);
        const MaterialsReport r = m.report();
        ASSERT_EQ(r.samples.size(), builtinSamples().size());
        for (const MaterialResult &s : r.samples) {
            const sim::Material &want = inst.scene().materials.at(s.name);
            EXPECT_NEAR(s.transmittanceDb, want.transmittanceDb, 0.5) << s.name;
            EXPECT_NEAR(s.reflectivityDb, want.reflectivityDb, 0.5) << s.name;
        }
    }
}

TEST(EndToEnd, VisibilityOfTheBrickWall)
{
    RadarConfig config = perRamp();
    config.processing.padding = 8;
    sim::Scene wall = emptyScene(8);
    wall.walls.push_back({{2.0, -6.0}, {2.0, 6.0}, "brick", {0.0, 3.0}});
    SimInstrument inst(wall, config);
    VisibilityParams p; // -50:50:1, 2 m, 10 per angle
    p.material = "brick";
    VisibilityProcedure v(inst, p);
    runToEnd(v);
    const VisibilityReport r = v.report();
    const sim::Material &brick = inst.scene().materials.at("brick");
    EXPECT_NEAR(r.visibilityDeg, brick.visibilityDeg, 3.0);
    RecordProperty("visibility_deg", std::to_string(r.visibilityDeg));
    RecordProperty("diffuse_db", std::to_string(r.diffuseDb));
}
