// The procedure runner from the Qt event loop with a scripted instrument: the states it goes
// through, the run controls in each, pause / resume / abort keeping what was measured.
#include "procedurerunner.h"
#include "parametersmodel.h"
#include "runcontrols.h"
#include "scriptedinstrument.h"
#include "waitfor.h"

#include "beamprocedure.h"

#include <QSignalSpy>

#include <gtest/gtest.h>

using namespace radar;
using namespace radar::wizards;
using characterization::ProcedureState;

namespace {
std::unique_ptr<ProcedureRunner> beamRunner(test::ScriptedInstrument &instrument, const QString &args)
{
    ParametersModel model(ProcedureKind::Beam);
    QString error;
    EXPECT_TRUE(model.applyArguments(args, error)) << error.toStdString();
    return std::make_unique<ProcedureRunner>(model.makeProcedure(instrument));
}
} // namespace

TEST(ProcedureRunner, RunsABeamCrossSectionToTheEndWithTheAnnotations)
{
    test::ScriptedInstrument instrument;
    auto runner = beamRunner(instrument, "--pan -20:20:5 --tilt 0 --per-node 3");
    std::vector<std::string> annotations;
    runner->setAnnotate([&](const std::string &text, std::int64_t) { annotations.push_back(text); });
    QSignalSpy finished(runner.get(), &ProcedureRunner::finished);
    QSignalSpy progress(runner.get(), &ProcedureRunner::progressed);
    runner->start();
    ASSERT_TRUE(test::waitFor([&] { return finished.count() == 1; }, 10000));
    EXPECT_EQ(runner->procedure()->state(), ProcedureState::Done);
    EXPECT_EQ(runner->done(), 9);
    EXPECT_EQ(progress.count(), 9);
    // run + check + one per node
    EXPECT_EQ(annotations.size(), 11u);
    auto *beam = dynamic_cast<characterization::BeamProcedure *>(runner->procedure());
    ASSERT_NE(beam, nullptr);
    const auto report = beam->report();
    ASSERT_TRUE(report.horizontal.has_value());
    EXPECT_NEAR(report.horizontal->widthDeg, 26.0, 1.0); // the scripted Gaussian's width
}

TEST(ProcedureRunner, ControlsFollowPauseResumeAndAbortAndStepsStay)
{
    test::ScriptedInstrument instrument;
    auto runner = beamRunner(instrument, "--pan -20:20:5 --tilt 0 --per-node 3");
    std::vector<ProcedureState> states;
    QObject::connect(runner.get(), &ProcedureRunner::stateChangedTo, [&](ProcedureState s) { states.push_back(s); });
    // Probe, check, then a move and a collect per node: the move to the fourth node is held.
    instrument.holdAtBegin = 9;
    runner->start();
    ASSERT_TRUE(test::waitFor([&] { return instrument.hold; }, 10000));
    QTest::qWait(50);
    EXPECT_EQ(runner->done(), 3);
    EXPECT_EQ(runner->procedure()->state(), ProcedureState::Moving);
    auto c = RunControlsModel::controls(runner->procedure()->state());
    EXPECT_TRUE(c.pause && !c.resume && c.abort);

    runner->pause();
    EXPECT_EQ(runner->procedure()->state(), ProcedureState::Paused);
    EXPECT_EQ(instrument.cancelled, 1);
    c = RunControlsModel::controls(runner->procedure()->state());
    EXPECT_TRUE(!c.pause && c.resume && c.abort);
    const int doneAtPause = runner->done();
    const double runningAtPause = runner->runningSeconds();
    QTest::qWait(50);
    EXPECT_DOUBLE_EQ(runner->runningSeconds(), runningAtPause); // pauses do not count as running
    EXPECT_EQ(runner->done(), doneAtPause);

    instrument.hold = false;
    instrument.holdAtBegin = instrument.begun + 3; // the repeated move, its collect, the next move
    runner->resume();
    ASSERT_TRUE(test::waitFor([&] { return instrument.hold; }, 5000));
    QTest::qWait(50);
    EXPECT_EQ(runner->done(), doneAtPause + 1);
    runner->abort();
    EXPECT_EQ(runner->procedure()->state(), ProcedureState::Aborted);
    c = RunControlsModel::controls(runner->procedure()->state());
    EXPECT_TRUE(!c.pause && !c.resume && !c.abort);
    auto *beam = dynamic_cast<characterization::BeamProcedure *>(runner->procedure());
    EXPECT_EQ(static_cast<int>(beam->run().nodes.size()), runner->done()); // measured nodes kept
    EXPECT_NE(std::find(states.begin(), states.end(), ProcedureState::Paused), states.end());
}
