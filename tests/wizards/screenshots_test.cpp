// The user guide's pictures: each wizard run on the simulator offscreen with coarse steps, its
// results page saved as docs/images/wizard-PROCEDURE.png. Only when RADAR_WIZARD_SCREENSHOTS
// names the folder to write to (with each PDF report beside it); otherwise the test checks that
// every wizard reaches its results.
#include "characterizewizard.h"
#include "resultspage.h"
#include "waitfor.h"
#include "wizardcontext.h"

#include "simserver.h"

#include <QDir>
#include <QTableWidget>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace radar;
using namespace radar::wizards;

namespace {
void runToResults(ProcedureKind kind, const QString &args)
{
    const auto srv = test::startSimServer();
    ASSERT_TRUE(srv);
    client::RadarClient client;
    client.connectToServer("127.0.0.1", srv->port());
    QTemporaryDir dir;
    CharacterizeWizard wizard(kind, &client, true);
    wizard.context()->recordingFolder = dir.path();
    wizard.show();
    QString error;
    ASSERT_TRUE(wizard.startAutomatically(args, error)) << error.toStdString();
    ASSERT_TRUE(test::waitFor([&] { return wizard.currentId() == CharacterizeWizard::Results; }, 120000))
        << procedureName(kind).toStdString() << " stuck at page " << wizard.currentId();
    EXPECT_FALSE(wizard.resultsPage()->figures().empty());
    // Materials: thesis Table 6.1 beside the summary, one row per sample with both values.
    QTableWidget *samples = wizard.resultsPage()->sampleTable();
    EXPECT_EQ(samples != nullptr, kind == ProcedureKind::Materials);
    if (samples) {
        EXPECT_EQ(samples->columnCount(), 3);
        EXPECT_GE(samples->rowCount(), 3);
        for (int r = 0; r < samples->rowCount(); ++r)
            for (int c = 1; c < 3; ++c)
                EXPECT_TRUE(samples->item(r, c)->text().endsWith(" dB")) << samples->item(r, c)->text().toStdString();
    }
    const QString folder = qEnvironmentVariable("RADAR_WIZARD_SCREENSHOTS");
    if (!folder.isEmpty()) {
        QTest::qWait(300); // let the charts lay out
        EXPECT_TRUE(wizard.grab().save(QDir(folder).filePath("wizard-" + procedureName(kind) + ".png")));
        // The PDF report beside it, to look at page by page (pdftoppm).
        QString error;
        EXPECT_TRUE(wizard.resultsPage()->exportPdf(QDir(folder).filePath("wizard-" + procedureName(kind) + ".pdf"), error))
            << error.toStdString();
    }
}
} // namespace

TEST(WizardScreens, RangeReachesItsResults) { runToResults(ProcedureKind::Range, "--from 0.5 --to 5.5 --step 0.25 --per-step 3"); }
TEST(WizardScreens, MaterialsReachItsResults) { runToResults(ProcedureKind::Materials, "--per-sample 3"); }
TEST(WizardScreens, VisibilityReachesItsResults) { runToResults(ProcedureKind::Visibility, "--angles -50:50:5 --per-angle 3"); }
TEST(WizardScreens, BeamReachesItsResults) { runToResults(ProcedureKind::Beam, "--pan -40:40:4 --tilt 0 --per-node 3"); }
