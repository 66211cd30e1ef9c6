// The wizards' page models: parameters (defaults, checks naming the field, the run's time),
// the check page's findings and reasons, and the run controls through the procedure's states.
#include "checkmodel.h"
#include "parametersmodel.h"
#include "runcontrols.h"

#include "beamprocedure.h"
#include "derivedparams.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace radar;
using namespace radar::wizards;
using characterization::ProcedureState;

TEST(ParametersModel, DefaultsAreCliDefaultsAndValidExceptTheRangesTargetDistance)
{
    ParametersModel beam(ProcedureKind::Beam);
    EXPECT_EQ(beam.value("pan"), "-40:40:1");
    EXPECT_EQ(beam.value("tilt"), "-40:40:1");
    EXPECT_EQ(beam.value("per-node"), "10");
    EXPECT_TRUE(beam.validate().isEmpty()) << beam.validate().toStdString();
    EXPECT_EQ(beam.stepCount(), 81 * 81);

    ParametersModel range(ProcedureKind::Range);
    EXPECT_TRUE(range.validate().contains("Target distance")) << range.validate().toStdString();
    range.setValue("target-distance", "6,5"); // a decimal comma is taken
    EXPECT_TRUE(range.validate().isEmpty()) << range.validate().toStdString();
    EXPECT_DOUBLE_EQ(std::get<characterization::RangeParams>(range.params()).targetDistanceM, 6.5);

    EXPECT_TRUE(ParametersModel(ProcedureKind::Materials).validate().isEmpty());
    EXPECT_TRUE(ParametersModel(ProcedureKind::Visibility).validate().isEmpty());
}

TEST(ParametersModel, BadValuesGetOneSentenceNamingTheField)
{
    ParametersModel beam(ProcedureKind::Beam);
    beam.setValue("per-node", "0");
    EXPECT_TRUE(beam.validate().contains("\"Frames per node\"")) << beam.validate().toStdString();
    EXPECT_FALSE(beam.validate().contains("--per-node"));
    EXPECT_EQ(beam.stepCount(), 0);
    EXPECT_TRUE(std::isnan(beam.estimatedSeconds(0.05)));
    beam.setValue("per-node", "10");
    beam.setValue("pan", "10:-10:0");
    EXPECT_TRUE(beam.validate().contains("\"Pan angles (deg)\"")) << beam.validate().toStdString();
    beam.setValue("pan", "abc");
    EXPECT_TRUE(beam.validate().contains("\"Pan angles (deg)\"")) << beam.validate().toStdString();

    ParametersModel range(ProcedureKind::Range);
    range.setValue("target-distance", "5");
    range.setValue("to", "0.2");
    // "--to" must not be taken for part of "--target-distance".
    EXPECT_TRUE(range.validate().contains("\"True range to (m)\"")) << range.validate().toStdString();
    range.setValue("to", "6");
    range.setValue("detector", "median");
    EXPECT_TRUE(range.validate().contains("max, threshold or cfar")) << range.validate().toStdString();
}

TEST(ParametersModel, ArgumentsSetFieldsByOptionNameAndRefuseOthers)
{
    ParametersModel beam(ProcedureKind::Beam);
    QString error;
    EXPECT_TRUE(beam.applyArguments("--pan -20:20:10 --tilt 0 --per-node 2", error)) << error.toStdString();
    EXPECT_EQ(beam.stepCount(), 5);
    EXPECT_FALSE(beam.applyArguments("--angles -10:10:1", error));
    EXPECT_TRUE(error.contains("--angles") && error.contains("--pan")) << error.toStdString();
    EXPECT_FALSE(beam.applyArguments("--pan", error)); // no value
    EXPECT_EQ(beam.value("pan"), "-20:20:10");
}

TEST(ParametersModel, TimeEstimateIsTheProceduresAndGrowsWithTheFrames)
{
    ParametersModel beam(ProcedureKind::Beam);
    QString error;
    ASSERT_TRUE(beam.applyArguments("--pan -40:40:1 --tilt 0 --per-node 10", error));
    const double period = derive(RadarConfig{}).framePeriodS;
    class None : public characterization::Instrument {
        void begin(const characterization::Request &) override {}
        characterization::Reply::Status poll(characterization::Reply &) override { return characterization::Reply::Status::Pending; }
    } none;
    characterization::BeamParams p;
    p.pan = {-40, 40, 1};
    p.tilt = {0, 0, 1};
    EXPECT_DOUBLE_EQ(beam.estimatedSeconds(period), characterization::BeamProcedure(none, p).estimatedSeconds(period));
    const double ten = beam.estimatedSeconds(period);
    beam.setValue("per-node", "20");
    EXPECT_GT(beam.estimatedSeconds(period), ten * 1.3);
    EXPECT_EQ(ParametersModel::formatDuration(45), "45 s");
    EXPECT_EQ(ParametersModel::formatDuration(200), "3 min 20 s");
    EXPECT_EQ(ParametersModel::formatDuration(3900), "1 h 05 min");
}

TEST(CheckModel, NotConnectedFailsEveryCheckWithTheReason)
{
    CheckInputs in;
    in.connectionReason = "cannot connect to 127.0.0.1:5025: Connection refused";
    const auto items = CheckModel::evaluate(ProcedureKind::Beam, in);
    ASSERT_EQ(items.size(), 4u);
    for (const CheckItem &i : items)
        EXPECT_EQ(i.status, CheckStatus::Failed) << i.title.toStdString();
    EXPECT_TRUE(items[0].reason.contains("Connection refused"));
    EXPECT_FALSE(CheckModel::passed(items));
}

TEST(CheckModel, LockDevicesAndTargetEachSayWhy)
{
    CheckInputs in;
    in.connected = true;
    in.lockHeld = false;
    client::DeviceInfo d;
    in.devices = d;
    in.target = TargetCheck{false, 3.2, 4.0};
    auto items = CheckModel::evaluate(ProcedureKind::Beam, in);
    EXPECT_EQ(items[1].status, CheckStatus::Failed);
    EXPECT_TRUE(items[1].reason.contains("another connection holds the lock"));
    EXPECT_EQ(items[2].status, CheckStatus::Warning); // no PTU: hand steps
    EXPECT_TRUE(items[2].reason.contains("-241"));
    EXPECT_EQ(items[3].status, CheckStatus::Failed);
    EXPECT_TRUE(items[3].reason.contains("3.20 m"));
    EXPECT_FALSE(CheckModel::passed(items));

    in.lockHeld = true;
    d.panTilt = true;
    in.devices = d;
    in.target = TargetCheck{true, 4.0, 35.0};
    items = CheckModel::evaluate(ProcedureKind::Beam, in);
    EXPECT_TRUE(CheckModel::passed(items));
    EXPECT_TRUE(items[3].reason.contains("4.00 m"));

    // Materials on a simulator without auto hand steps: by hand (a warning), still passes.
    d.simulation = true;
    in.devices = d;
    items = CheckModel::evaluate(ProcedureKind::Materials, in);
    EXPECT_EQ(items[2].status, CheckStatus::Warning);
    in.autoHandSteps = true;
    EXPECT_EQ(CheckModel::evaluate(ProcedureKind::Materials, in)[2].status, CheckStatus::Ok);
    in.target.reset();
    EXPECT_FALSE(CheckModel::passed(CheckModel::evaluate(ProcedureKind::Materials, in))); // still measuring
}

TEST(CheckModel, FindTargetTakesTheStrongestEchoInTheBandAgainstItsMedian)
{
    const RadarConfig config;
    const DerivedParams d = derive(config);
    std::vector<float> db(static_cast<std::size_t>(d.binCount), -80.0f);
    const int bin = d.binOfRange(4.0);
    db[static_cast<std::size_t>(bin)] = -30.0f;
    TargetCheck t = CheckModel::findTarget(db, config);
    EXPECT_TRUE(t.found);
    EXPECT_NEAR(t.rangeM, bin * d.binM, 1e-9);
    EXPECT_NEAR(t.marginDb, 50.0, 1e-6);
    db[static_cast<std::size_t>(bin)] = -75.0f;
    t = CheckModel::findTarget(db, config);
    EXPECT_FALSE(t.found);
    EXPECT_NEAR(t.marginDb, 5.0, 1e-6);
}

TEST(RunControlsModel, ButtonsFollowTheStates)
{
    auto c = RunControlsModel::controls(ProcedureState::Collecting);
    EXPECT_TRUE(c.pause && !c.resume && c.abort);
    c = RunControlsModel::controls(ProcedureState::Moving);
    EXPECT_TRUE(c.pause && !c.resume && c.abort);
    c = RunControlsModel::controls(ProcedureState::Paused);
    EXPECT_TRUE(!c.pause && c.resume && c.abort);
    for (ProcedureState s : {ProcedureState::Idle, ProcedureState::Analysing, ProcedureState::Done, ProcedureState::Failed, ProcedureState::Aborted}) {
        c = RunControlsModel::controls(s);
        EXPECT_TRUE(!c.pause && !c.resume && !c.abort) << characterization::toString(s);
    }
}

TEST(RunControlsModel, TimeLeftFromThePaceOnceAStepIsDone)
{
    EXPECT_DOUBLE_EQ(RunControlsModel::timeLeftS(0, 10, 2.0, 50.0), 48.0);
    EXPECT_DOUBLE_EQ(RunControlsModel::timeLeftS(0, 10, 60.0, 50.0), 0.0);
    EXPECT_DOUBLE_EQ(RunControlsModel::timeLeftS(4, 10, 8.0, 50.0), 12.0);
    EXPECT_DOUBLE_EQ(RunControlsModel::timeLeftS(10, 10, 8.0, 50.0), 0.0);
    EXPECT_TRUE(std::isnan(RunControlsModel::timeLeftS(0, 0, 1.0, 5.0)));
}
