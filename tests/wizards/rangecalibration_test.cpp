// The range wizard's "Save calibration..." (issue 12): after a coarse range run on the simulator
// the results page offers it, and the file it writes is the report's fit as core's
// RangeCalibration, which loads back.
#include "characterizewizard.h"
#include "resultspage.h"
#include "runpage.h"
#include "waitfor.h"
#include "wizardcontext.h"

#include "rangecalibration.h"
#include "simserver.h"

#include <QPushButton>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace radar;
using namespace radar::wizards;

TEST(RangeCalibrationWizard, ResultsPageSavesTheFitAsACalibration)
{
    const auto srv = test::startSimServer();
    ASSERT_TRUE(srv);
    client::RadarClient client;
    client.connectToServer("127.0.0.1", srv->port());
    QTemporaryDir dir;
    CharacterizeWizard wizard(ProcedureKind::Range, &client, true);
    wizard.context()->recordingFolder = dir.path();
    wizard.show();
    QString error;
    ASSERT_TRUE(wizard.startAutomatically("--target-distance 6 --from 1 --to 5 --step 0.5 --per-step 2", error))
        << error.toStdString();
    ASSERT_TRUE(test::waitFor([&] { return wizard.currentId() == CharacterizeWizard::Results; }, 90000))
        << "stuck at page " << wizard.currentId() << ": " << wizard.runPage()->statusText().toStdString();
    QPushButton *save = wizard.resultsPage()->calibrationButton();
    EXPECT_TRUE(save->isVisible());
    EXPECT_TRUE(save->isEnabled());
    const QString path = dir.filePath("cal.json");
    ASSERT_TRUE(wizard.resultsPage()->exportCalibration(path, error)) << error.toStdString();
    RangeCalibration c;
    std::string why;
    ASSERT_TRUE(loadRangeCalibration(path.toStdString(), c, why)) << why;
    const AnyReport report = wizard.context()->report();
    const auto &range = std::get<characterization::RangeReport>(report);
    ASSERT_TRUE(range.fit.ok);
    EXPECT_DOUBLE_EQ(c.scale, range.fit.scale);
    EXPECT_DOUBLE_EQ(c.offsetM, range.fit.offsetM);
    EXPECT_EQ(c.points, range.fit.n);
    EXPECT_NEAR(c.scale, 1.0, 0.02);
    EXPECT_NE(c.server.find("Lambda-SIM"), std::string::npos) << c.server;
    EXPECT_TRUE(c.config.contains("config_id")) << c.config.dump(); // CONFigure:ALL?'s object
    // Where it cannot be written: one sentence naming the file, nothing left behind.
    EXPECT_FALSE(wizard.resultsPage()->exportCalibration("/nonexistent-dir/cal.json", error));
    EXPECT_TRUE(error.contains("/nonexistent-dir/cal.json")) << error.toStdString();
}
