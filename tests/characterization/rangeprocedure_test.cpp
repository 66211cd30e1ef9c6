// The range procedure's moves: the stage where its travel allows, the simulator's sensor
// placement or a hand step (with the true distance typed) beyond; its report and rebuild.

#include "rangeprocedure.h"
#include "reportjson.h"
#include "scriptedinstrument.h"

#include "derivedparams.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace radar;
using namespace radar::characterization;
using namespace radar::characterization::test;

namespace {

double g_targetM = 3.0; // from the sensor's start

// The target seen from where the sensor is: start at (0,0) facing +x, stage along +x.
std::vector<float> rangeSpectrum(const DeviceState &s)
{
    const DerivedParams d = derive(RadarConfig{});
    const double range = g_targetM - s.x - s.stageM;
    return targetSpectrum(d.binCount, d.binOfRange(range), -20.0);
}

RangeParams params(double from, double to, double step)
{
    RangeParams p;
    p.targetDistanceM = g_targetM;
    p.trueRange = {from, to, step};
    p.perStep = 2;
    return p;
}

void runToEnd(Procedure &p)
{
    for (int i = 0; i < 100000 && !p.finished(); ++i)
        p.step();
}

} // namespace

namespace {

ScriptedInstrument &simulatorWithStage(ScriptedInstrument &inst)
{
    inst.spectrum = rangeSpectrum;
    inst.info.hasStage = true;
    inst.info.stageMinM = 0.0;
    inst.info.stageMaxM = 2.0;
    inst.info.isSimulator = inst.info.autoHandSteps = true;
    inst.info.startPose = {0.0f, 0.0f, 1.3f, 0.0f};
    return inst;
}

std::vector<Request> movesOf(const ScriptedInstrument &inst)
{
    std::vector<Request> moves;
    for (const Request &r : inst.log)
        if (r.kind != Request::Kind::Collect && r.kind != Request::Kind::Probe)
            moves.push_back(r);
    return moves;
}

// Every frame's maximum-bin estimate within half a bin of the step's true range.
void expectMeasuredTrue(const nlohmann::json &report)
{
    const double binM = derive(RadarConfig{}).binM;
    for (const auto &s : report["steps"])
        for (const auto &m : s["measured_m"])
            EXPECT_LE(std::abs(m.get<double>() - s["true_m"].get<double>()), binM / 2 + 1e-9) << s["true_m"];
}

} // namespace

TEST(RangeProcedure, StageWithinItsTravel)
{
    ScriptedInstrument inst;
    RangeProcedure range(simulatorWithStage(inst), params(1.0, 3.0, 0.5));
    range.start();
    runToEnd(range);
    ASSERT_EQ(range.state(), ProcedureState::Done) << range.failureReason();
    const std::vector<Request> moves = movesOf(inst);
    ASSERT_EQ(moves.size(), 5u);
    for (std::size_t i = 0; i < moves.size(); ++i) {
        EXPECT_EQ(moves[i].kind, Request::Kind::MoveStage);
        EXPECT_NEAR(moves[i].stageM, 2.0 - 0.5 * static_cast<double>(i), 1e-12);
    }
    const nlohmann::json j = range.reportJson("r.rlr");
    for (const char *key : {"procedure", "server", "config", "recording", "steps", "error", "refined_error", "fit"})
        EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_EQ(j["steps"].size(), 5u);
    for (const char *key : {"true_m", "measured_m", "refined_m"})
        EXPECT_TRUE(j["steps"][0].contains(key)) << key;
    for (const char *key : {"mean_m", "std_m", "rms_m", "n"})
        EXPECT_TRUE(j["error"].contains(key)) << key;
    EXPECT_TRUE(j["fit"].contains("scale") && j["fit"].contains("offset_m"));
    expectMeasuredTrue(j);
}

TEST(RangeProcedure, SensorPlacementBeyondTheStagesTravelAndStageOnTopOfIt)
{
    // Target 4 m away: true 1.5 m needs the sensor 2.5 m forward, beyond the stage's 2 m: a
    // placement at 2.5 m. Then 2.0 m needs 2.0 m: the stage would have to go back -0.5 m, so a
    // placement again.
    g_targetM = 4.0;
    ScriptedInstrument inst;
    RangeProcedure range(simulatorWithStage(inst), params(1.5, 2.0, 0.5));
    range.start();
    runToEnd(range);
    ASSERT_EQ(range.state(), ProcedureState::Done) << range.failureReason();
    const std::vector<Request> moves = movesOf(inst);
    ASSERT_EQ(moves.size(), 2u);
    EXPECT_EQ(moves[0].kind, Request::Kind::PlaceSensor);
    EXPECT_NEAR(moves[0].x, 2.5, 1e-12);
    EXPECT_EQ(moves[1].kind, Request::Kind::PlaceSensor);
    EXPECT_NEAR(moves[1].x, 2.0, 1e-12);
    expectMeasuredTrue(range.reportJson("r"));
    g_targetM = 3.0;
}

TEST(RangeProcedure, RefusedStageMoveFallsBackToPlacement)
{
    ScriptedInstrument inst;
    inst.spectrum = rangeSpectrum;
    inst.info.hasStage = true; // travel unknown: the stage is tried first
    inst.info.isSimulator = inst.info.autoHandSteps = true;
    inst.info.startPose = {0.0f, 0.0f, 1.3f, 0.0f};
    Reply refused;
    refused.status = Reply::Status::Refused;
    refused.reason = "STAG:POS 2.5 is out of range";
    inst.overrides[1] = refused; // the first step's stage move
    RangeProcedure range(inst, params(0.5, 1.0, 0.5));
    range.start();
    runToEnd(range);
    ASSERT_EQ(range.state(), ProcedureState::Done) << range.failureReason();
    EXPECT_EQ(inst.log[1].kind, Request::Kind::MoveStage);
    EXPECT_EQ(inst.log[2].kind, Request::Kind::PlaceSensor);
    EXPECT_NEAR(inst.log[2].x, 2.5, 1e-12);
    EXPECT_EQ(inst.log[4].kind, Request::Kind::MoveStage);
}

TEST(RangeProcedure, HandStepsTakeTheTypedDistance)
{
    ScriptedInstrument inst;
    Reply typed;
    typed.status = Reply::Status::Done;
    typed.value = 1.234;
    inst.overrides[1] = typed;
    RangeProcedure range(inst, params(1.0, 1.5, 0.5));
    RecordingObserver obs;
    range.setObserver(&obs);
    range.start();
    runToEnd(range);
    ASSERT_EQ(range.state(), ProcedureState::Done) << range.failureReason();
    EXPECT_EQ(inst.log[1].kind, Request::Kind::HandStep);
    EXPECT_NE(inst.log[1].instruction.find("1.000 m away"), std::string::npos) << inst.log[1].instruction;
    EXPECT_FALSE(inst.log[1].valuePrompt.empty());
    ASSERT_EQ(range.run().steps.size(), 2u);
    EXPECT_DOUBLE_EQ(range.run().steps[0].trueM, 1.234);
    EXPECT_DOUBLE_EQ(range.run().steps[1].trueM, 1.5);
    // The typed distance is what the recording says too.
    AnyRun rebuilt;
    std::string error;
    ASSERT_TRUE(rebuildRun(obs.annotations, {inst.info.idn, inst.info.configJson, inst.info.config},
                           [&](std::uint64_t seq, Frame &f) { f = inst.recorded.at(seq); return true; }, rebuilt, error))
        << error;
    EXPECT_EQ(reportJson(rebuilt, "r"), range.reportJson("r"));
}
