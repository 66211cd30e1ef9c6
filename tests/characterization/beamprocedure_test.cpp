// The beam procedure's state machine with a scripted instrument: the order of its requests,
// pause/resume/abort keeping what was measured, failures with their reasons, the report's keys
// and the report rebuilt from the annotations alone.

#include "beamprocedure.h"
#include "lobeanalysis.h"
#include "reportjson.h"
#include "scriptedinstrument.h"

#include "derivedparams.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace radar;
using namespace radar::characterization;
using namespace radar::characterization::test;

namespace {

constexpr double kReflectorM = 4.0;

// A beam 12 deg wide in pan and 20 deg in tilt (Gaussian in power) pointing at the reflector.
std::vector<float> beamSpectrum(const DeviceState &s)
{
    const DerivedParams d = derive(RadarConfig{});
    const double u = 2.0 * s.panDeg / 12.0, v = 2.0 * s.tiltDeg / 20.0;
    return targetSpectrum(d.binCount, d.binOfRange(kReflectorM), -20.0 - kHalfPowerDb * (u * u + v * v));
}

void runToEnd(Procedure &p, int maxSteps = 100000)
{
    for (int i = 0; i < maxSteps && !p.finished() && !p.paused(); ++i)
        p.step();
}

BeamParams panScan(double from, double to, double step, int perNode = 2)
{
    BeamParams p;
    p.pan = {from, to, step};
    p.tilt = {0, 0, 1};
    p.perNode = perNode;
    return p;
}

} // namespace

TEST(BeamProcedure, RequestsInOrderAndWidthOfTheScriptedBeam)
{
    ScriptedInstrument inst;
    inst.spectrum = beamSpectrum;
    BeamProcedure beam(inst, panScan(-20, 20, 1));
    RecordingObserver obs;
    beam.setObserver(&obs);
    ASSERT_TRUE(beam.start());
    EXPECT_EQ(beam.state(), ProcedureState::Checking);
    runToEnd(beam);
    ASSERT_EQ(beam.state(), ProcedureState::Done) << beam.failureReason();
    // Probe, the check's frames, then per node a move and its frames.
    ASSERT_EQ(inst.log.size(), 2u + 2u * 41u);
    EXPECT_EQ(inst.log[0].kind, Request::Kind::Probe);
    EXPECT_EQ(inst.log[1].kind, Request::Kind::Collect);
    for (int i = 0; i < 41; ++i) {
        const Request &move = inst.log[2 + 2 * static_cast<std::size_t>(i)];
        EXPECT_EQ(move.kind, Request::Kind::MovePanTilt);
        EXPECT_DOUBLE_EQ(move.panDeg, -20.0 + i);
        EXPECT_EQ(inst.log[3 + 2 * static_cast<std::size_t>(i)].count, 2);
    }
    EXPECT_EQ(obs.lastDone, 41);
    EXPECT_EQ(obs.started.front(), "pan -20 deg, tilt 0 deg");
    const BeamReport r = beam.report();
    EXPECT_NEAR(r.reflectorM, derive(RadarConfig{}).binOfRange(kReflectorM) * derive(RadarConfig{}).binM, 1e-9);
    ASSERT_TRUE(r.horizontal.has_value());
    EXPECT_FALSE(r.vertical.has_value());
    EXPECT_NEAR(r.horizontal->widthDeg, 12.0, 1e-4); // crossings on nodes (+-6)
    EXPECT_NEAR(r.horizontal->fit.widthDeg, 12.0, 1e-3);
    EXPECT_TRUE(r.horizontal->sidelobes.empty());
}

TEST(BeamProcedure, MeshIsScannedSerpentineAndGivesBothCrossSections)
{
    ScriptedInstrument inst;
    inst.spectrum = beamSpectrum;
    BeamParams p;
    p.pan = {-30, 30, 2};
    p.tilt = {-30, 30, 2};
    p.perNode = 1;
    BeamProcedure beam(inst, p);
    beam.start();
    runToEnd(beam);
    ASSERT_EQ(beam.state(), ProcedureState::Done) << beam.failureReason();
    EXPECT_EQ(beam.stepCount(), 31 * 31);
    // Second row runs backwards: its first move is at pan 30.
    const Request &rowTwo = inst.log[2 + 2 * 31];
    EXPECT_DOUBLE_EQ(rowTwo.panDeg, 30.0);
    EXPECT_DOUBLE_EQ(rowTwo.tiltDeg, -28.0);
    const BeamReport r = beam.report();
    ASSERT_TRUE(r.horizontal && r.vertical);
    EXPECT_NEAR(r.horizontal->widthDeg, 12.0, 0.1);
    EXPECT_NEAR(r.vertical->widthDeg, 20.0, 0.1);
    EXPECT_NEAR(r.vertical->fit.widthDeg, 20.0, 1e-3);
    EXPECT_EQ(r.nodes.size(), 31u * 31u);
}

TEST(BeamProcedure, ReportHasTheContractKeys)
{
    ScriptedInstrument inst;
    inst.spectrum = beamSpectrum;
    BeamProcedure beam(inst, panScan(-10, 10, 1, 1));
    beam.start();
    runToEnd(beam);
    const nlohmann::json j = beam.reportJson("run.rlr");
    for (const char *key : {"procedure", "server", "config", "recording", "nodes", "horizontal", "vertical"})
        EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_EQ(j["procedure"], "beam");
    EXPECT_EQ(j["server"], inst.info.idn);
    EXPECT_EQ(j["recording"], "run.rlr");
    EXPECT_TRUE(j["config"].is_object());
    EXPECT_TRUE(j["vertical"].is_null());
    const auto &node = j["nodes"].at(10);
    EXPECT_EQ(node["pan_deg"], 0.0);
    EXPECT_EQ(node["tilt_deg"], 0.0);
    EXPECT_DOUBLE_EQ(node["level_db"].get<double>(), 0.0);
    for (const char *key : {"width_deg", "peak_deg", "sidelobes"})
        EXPECT_TRUE(j["horizontal"].contains(key)) << key;
    EXPECT_TRUE(j["horizontal"]["sidelobes"].is_array());
    // The CSV: a header and one line per frame of each node.
    const std::string csv = beam.csv();
    EXPECT_EQ(csv.rfind("step,pan_deg,tilt_deg,seq,gated_level_db\n", 0), 0u);
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 21);
}

TEST(BeamProcedure, PauseResumeKeepsDataAndRepeatsTheInterruptedRequest)
{
    ScriptedInstrument inst;
    inst.spectrum = beamSpectrum;
    inst.pendingPolls = 2; // an asynchronous host: each answer takes a few polls
    BeamProcedure beam(inst, panScan(-10, 10, 1));
    beam.start();
    while (beam.stepsDone() < 4)
        beam.step();
    // Mid-move of the fifth node.
    while (beam.state() != ProcedureState::Collecting)
        beam.step();
    const std::size_t requests = inst.log.size();
    beam.pause();
    EXPECT_EQ(beam.state(), ProcedureState::Paused);
    EXPECT_EQ(inst.cancels, 1);
    for (int i = 0; i < 10; ++i)
        EXPECT_FALSE(beam.step()); // nothing goes on while paused
    EXPECT_EQ(inst.log.size(), requests);
    EXPECT_EQ(beam.run().nodes.size(), 4u);
    beam.resume();
    EXPECT_EQ(beam.state(), ProcedureState::Collecting);
    EXPECT_EQ(inst.log.back().kind, Request::Kind::Collect); // the interrupted collect again
    runToEnd(beam);
    ASSERT_EQ(beam.state(), ProcedureState::Done);
    EXPECT_EQ(beam.run().nodes.size(), 21u);
    EXPECT_NEAR(beam.report().horizontal->widthDeg, 12.0, 1e-4);
}

TEST(BeamProcedure, AbortKeepsTheMeasuredNodes)
{
    ScriptedInstrument inst;
    inst.spectrum = beamSpectrum;
    BeamProcedure beam(inst, panScan(-5, 5, 1));
    beam.start();
    while (beam.stepsDone() < 3)
        beam.step();
    beam.abort();
    EXPECT_EQ(beam.state(), ProcedureState::Aborted);
    EXPECT_FALSE(beam.step());
    EXPECT_EQ(beam.run().nodes.size(), 3u);
    EXPECT_EQ(beam.reportJson("x")["nodes"].size(), 3u);
}

TEST(BeamProcedure, LostConnectionFailsWithTheReasonAndKeepsData)
{
    ScriptedInstrument inst;
    inst.spectrum = beamSpectrum;
    inst.loseAt = 2 + 2 * 3 + 1; // the fourth node's frames
    BeamProcedure beam(inst, panScan(-5, 5, 1));
    RecordingObserver obs;
    beam.setObserver(&obs);
    beam.start();
    runToEnd(beam);
    EXPECT_EQ(beam.state(), ProcedureState::Failed);
    EXPECT_NE(beam.failureReason().find("connection"), std::string::npos) << beam.failureReason();
    ASSERT_EQ(obs.failures.size(), 1u);
    EXPECT_EQ(beam.run().nodes.size(), 3u);
    EXPECT_EQ(beam.report().nodes.size(), 3u);
}

TEST(BeamProcedure, NoTargetFailsTheCheck)
{
    ScriptedInstrument inst; // flat spectrum: nothing stands out
    BeamProcedure beam(inst, panScan(-5, 5, 1));
    beam.start();
    runToEnd(beam);
    EXPECT_EQ(beam.state(), ProcedureState::Failed);
    EXPECT_NE(beam.failureReason().find("no target stands out"), std::string::npos) << beam.failureReason();
    EXPECT_EQ(inst.log.size(), 2u); // nothing moved
}

TEST(BeamProcedure, WithoutPanTiltEveryNodeIsAHandStepAndCancelFails)
{
    ScriptedInstrument inst;
    inst.spectrum = beamSpectrum;
    inst.info.hasPanTilt = false;
    Reply cancelled;
    cancelled.status = Reply::Status::Cancelled;
    cancelled.reason = "stdin ended";
    inst.overrides[2 + 2 * 2] = cancelled; // the third node's hand step
    BeamProcedure beam(inst, panScan(-5, 5, 1));
    beam.start();
    runToEnd(beam);
    EXPECT_EQ(inst.log[2].kind, Request::Kind::HandStep);
    EXPECT_NE(inst.log[2].instruction.find("pan -5 deg"), std::string::npos) << inst.log[2].instruction;
    EXPECT_EQ(beam.state(), ProcedureState::Failed);
    EXPECT_NE(beam.failureReason().find("hand step was not done"), std::string::npos) << beam.failureReason();
    EXPECT_EQ(beam.run().nodes.size(), 2u);
}

TEST(BeamProcedure, ReportRebuiltFromAnnotationsIsIdentical)
{
    ScriptedInstrument inst;
    inst.spectrum = beamSpectrum;
    BeamParams p;
    p.pan = {-6, 6, 3};
    p.tilt = {-4, 4, 2};
    p.perNode = 3;
    BeamProcedure beam(inst, p);
    RecordingObserver obs;
    beam.setObserver(&obs);
    beam.start();
    runToEnd(beam);
    ASSERT_EQ(beam.state(), ProcedureState::Done);
    AnyRun rebuilt;
    std::string error;
    const RunContext context{inst.info.idn, inst.info.configJson, inst.info.config};
    ASSERT_TRUE(rebuildRun(obs.annotations, context,
                           [&](std::uint64_t seq, Frame &f) {
                               auto it = inst.recorded.find(seq);
                               if (it == inst.recorded.end())
                                   return false;
                               f = it->second;
                               return true;
                           },
                           rebuilt, error))
        << error;
    EXPECT_EQ(reportJson(rebuilt, "run.rlr"), beam.reportJson("run.rlr"));
    EXPECT_EQ(reportCsv(rebuilt), beam.csv());
    // A frame missing from the recording is an error naming it.
    inst.recorded.erase(inst.recorded.begin());
    EXPECT_FALSE(rebuildRun(obs.annotations, context,
                            [&](std::uint64_t seq, Frame &f) {
                                auto it = inst.recorded.find(seq);
                                if (it == inst.recorded.end())
                                    return false;
                                f = it->second;
                                return true;
                            },
                            rebuilt, error));
    EXPECT_NE(error.find("seq 1 "), std::string::npos) << error;
}
