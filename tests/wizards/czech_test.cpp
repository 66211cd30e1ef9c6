// The wizards in Czech, with the workbench's own translation file: QWizard's buttons (Qt's own
// Czech is often not installed) and the angles of the results table.
#include "characterizewizard.h"
#include "reportsummary.h"

#include "radarclient.h"

#include <QCoreApplication>
#include <QFile>
#include <QTranslator>

#include <gtest/gtest.h>

using namespace radar;
using namespace radar::wizards;

namespace {
struct Czech {
    QTranslator translator;
    bool loaded = false;
    Czech()
    {
        const QString qm = QStringLiteral(RADAR_BINARY_DIR "/app/workbench/workbench_cs.qm");
        loaded = QFile::exists(qm) && translator.load(qm) && QCoreApplication::installTranslator(&translator);
    }
    ~Czech() { QCoreApplication::removeTranslator(&translator); }
};
} // namespace

TEST(WizardCzech, ButtonsAndAnglesReadInCzech)
{
    Czech cs;
    ASSERT_TRUE(cs.loaded) << "workbench_cs.qm is built with radar-workbench (its lrelease step)";
    client::RadarClient client;
    CharacterizeWizard wizard(ProcedureKind::Beam, &client, true);
    EXPECT_EQ(wizard.buttonText(QWizard::FinishButton).toStdString(), "&Dokončit");
    EXPECT_EQ(wizard.buttonText(QWizard::NextButton).toStdString(), "&Další >");
    EXPECT_EQ(wizard.buttonText(QWizard::BackButton).toStdString(), "< &Zpět");

    characterization::BeamReport beam;
    beam.horizontal = characterization::CrossSection{};
    beam.horizontal->anglesDeg = {-10, 0, 10};
    beam.horizontal->levelsDb = {-3, 0, -3};
    beam.horizontal->widthDeg = 25.8;
    bool found = false;
    for (const auto &[label, value] : summaryRows(beam)) {
        EXPECT_FALSE(value.contains(QStringLiteral("deg"))) << label.toStdString() << ": " << value.toStdString();
        found = found || value == QStringLiteral("25.8°");
    }
    EXPECT_TRUE(found);
}
