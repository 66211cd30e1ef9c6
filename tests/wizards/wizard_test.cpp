// A whole wizard on the simulator, offscreen: the beam wizard started as --characterize starts
// it (coarse steps), through check and parameters to the results, with the exports and the
// run's recording; and the check page's reasons when the server is gone.
#include "characterizewizard.h"
#include "checkpage.h"
#include "parameterspage.h"
#include "resultspage.h"
#include "runpage.h"
#include "waitfor.h"
#include "wizardcontext.h"

#include "simserver.h"
#include "recordingreader.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace radar;
using namespace radar::wizards;

TEST(Wizard, BeamRunsOnTheSimulatorToItsResultsAndExports)
{
    const auto srv = test::startSimServer();
    ASSERT_TRUE(srv);
    client::RadarClient client;
    client.connectToServer("127.0.0.1", srv->port());
    QTemporaryDir dir;
    CharacterizeWizard wizard(ProcedureKind::Beam, &client, true);
    wizard.context()->recordingFolder = dir.path();
    wizard.show();
    QString error;
    ASSERT_TRUE(wizard.startAutomatically("--pan -30:30:5 --tilt 0 --per-node 3", error)) << error.toStdString();
    EXPECT_FALSE(wizard.startAutomatically("--samples glass", error));

    ASSERT_TRUE(test::waitFor([&] { return wizard.currentId() == CharacterizeWizard::Run; }, 20000))
        << "stuck at page " << wizard.currentId();
    for (const CheckItem &i : wizard.checkPage()->items())
        EXPECT_NE(i.status, CheckStatus::Failed) << i.title.toStdString() << ": " << i.reason.toStdString();
    EXPECT_TRUE(wizard.parametersPage()->estimate().contains("Steps: 13.")) << wizard.parametersPage()->estimate().toStdString();
    // While it runs, pause is offered and resume is not.
    ASSERT_TRUE(test::waitFor([&] { return wizard.runPage()->pauseButton()->isEnabled() || wizard.currentId() == CharacterizeWizard::Results; }, 10000));
    if (wizard.currentId() == CharacterizeWizard::Run) {
        EXPECT_FALSE(wizard.runPage()->resumeButton()->isEnabled());
    }

    ASSERT_TRUE(test::waitFor([&] { return wizard.currentId() == CharacterizeWizard::Results; }, 60000))
        << wizard.runPage()->statusText().toStdString();
    EXPECT_FALSE(wizard.runPage()->pauseButton()->isEnabled());
    EXPECT_FALSE(wizard.runPage()->abortButton()->isEnabled());
    EXPECT_GE(wizard.resultsPage()->figures().size(), 2u); // cross-sections + polar
    EXPECT_GT(wizard.resultsPage()->table()->rowCount(), 3);

    const QString json = dir.filePath("beam.json"), csv = dir.filePath("beam.csv"), pdf = dir.filePath("beam.pdf");
    ASSERT_TRUE(wizard.resultsPage()->exportJson(json, error)) << error.toStdString();
    ASSERT_TRUE(wizard.resultsPage()->exportCsv(csv, error)) << error.toStdString();
    ASSERT_TRUE(wizard.resultsPage()->exportPdf(pdf, error)) << error.toStdString();
    QFile jf(json);
    ASSERT_TRUE(jf.open(QIODevice::ReadOnly));
    const QJsonObject report = QJsonDocument::fromJson(jf.readAll()).object();
    EXPECT_EQ(report["procedure"].toString(), "beam");
    EXPECT_EQ(report["nodes"].toArray().size(), 13);
    EXPECT_TRUE(report["server"].toString().contains("Lambda-SIM"));
    EXPECT_TRUE(report["vertical"].isNull());
    // The beam-roof scene's sensor has a 26 deg azimuth beam.
    EXPECT_NEAR(report["horizontal"].toObject()["width_deg"].toDouble(), 26.0, 2.0);
    QFile cf(csv);
    ASSERT_TRUE(cf.open(QIODevice::ReadOnly));
    EXPECT_EQ(cf.readAll().count('\n'), 1 + 13 * 3); // header + a line per frame
    QFile pf(pdf);
    ASSERT_TRUE(pf.open(QIODevice::ReadOnly));
    EXPECT_TRUE(pf.read(5).startsWith("%PDF"));
    EXPECT_GT(pf.size(), 20000);

    // The run's recording: every step's frames and the annotations that name them.
    recording::RecordingReader reader;
    std::string readError;
    ASSERT_TRUE(reader.open(report["recording"].toString().toStdString(), readError)) << readError;
    EXPECT_EQ(reader.frameCount(), 3u + 13u * 3u); // the check's frames, then every node's
    std::vector<recording::AnnotationRecord> notes;
    ASSERT_TRUE(reader.annotations(notes, readError)) << readError;
    EXPECT_EQ(notes.size(), 1u + 1u + 13u); // run, check, nodes
}

TEST(Wizard, CheckPageSaysWhyWithoutAServer)
{
    client::RadarClient client;
    client.setReconnectDelaysMs(10000, 10000);
    client.connectToServer("127.0.0.1", 1); // nothing listens there
    ASSERT_TRUE(test::waitFor([&] { return client.state() != client::RadarClient::State::Connecting; }, 5000));
    CharacterizeWizard wizard(ProcedureKind::Materials, &client, false);
    wizard.show();
    wizard.next();
    ASSERT_EQ(wizard.currentId(), CharacterizeWizard::Check);
    ASSERT_TRUE(test::waitFor([&] { return !wizard.checkPage()->checking(); }, 5000));
    EXPECT_FALSE(wizard.checkPage()->isComplete());
    EXPECT_FALSE(wizard.button(QWizard::NextButton)->isEnabled());
    const auto &items = wizard.checkPage()->items();
    ASSERT_EQ(items.size(), 4u);
    EXPECT_EQ(items[0].status, CheckStatus::Failed);
    EXPECT_TRUE(items[0].reason.contains("127.0.0.1:1")) << items[0].reason.toStdString();
}

TEST(Wizard, ParametersPageRefusesBadValuesWithTheFieldsName)
{
    client::RadarClient client;
    CharacterizeWizard wizard(ProcedureKind::Visibility, &client, false);
    ParametersPage *page = wizard.parametersPage();
    page->field("per-angle")->setText("0");
    EXPECT_FALSE(page->isComplete());
    EXPECT_TRUE(page->message().contains("Frames per angle")) << page->message().toStdString();
    page->field("per-angle")->setText("5");
    page->field("angles")->setText("-30:30:10");
    EXPECT_TRUE(page->isComplete()) << page->message().toStdString();
    EXPECT_TRUE(page->estimate().contains("Steps: 7.")) << page->estimate().toStdString();
}
