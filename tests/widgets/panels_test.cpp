#include "compassheading.h"
#include "connectionpanel.h"
#include "devicespanel.h"
#include "parameterpanel.h"
#include "recordingpanel.h"

#include <QComboBox>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTest>

#include <gtest/gtest.h>

#include <cmath>

using namespace radar;
using namespace radar::widgets;

TEST(ParameterPanel, TypingABadValueMarksTheFieldAndDisablesApply)
{
    ParameterPanel panel;
    panel.setConnected(true);
    EXPECT_TRUE(panel.applyEnabled());
    auto *samples = qobject_cast<QSpinBox *>(panel.fieldWidget("samples"));
    ASSERT_NE(samples, nullptr);
    samples->selectAll();
    QTest::keyClicks(samples, "4096");
    EXPECT_EQ(panel.model()->config().adc.samples, 4096);
    EXPECT_FALSE(panel.applyEnabled());
    EXPECT_TRUE(samples->styleSheet().contains("#ffd2d2"));
    EXPECT_TRUE(panel.errorText().contains("16384"));
    EXPECT_FALSE(samples->toolTip().isEmpty());
    samples->selectAll();
    QTest::keyClicks(samples, "288");
    EXPECT_TRUE(panel.applyEnabled());
    EXPECT_FALSE(samples->styleSheet().contains("#ffd2d2"));
}

TEST(ParameterPanel, DerivedValuesUpdateAsYouTypeAndNonDefaultsAreHighlighted)
{
    ParameterPanel panel;
    auto *padding = qobject_cast<QSpinBox *>(panel.fieldWidget("padding"));
    ASSERT_NE(padding, nullptr);
    padding->selectAll();
    QTest::keyClicks(padding, "8");
    RadarConfig c;
    c.processing.padding = 8;
    EXPECT_TRUE(panel.derivedText("fft_length").startsWith(QString::number(derive(c).fftLength)));
    EXPECT_TRUE(padding->styleSheet().contains("#fff3bf"));
    EXPECT_TRUE(panel.fieldWidget("window")->styleSheet().isEmpty());
}

TEST(ParameterPanel, NotANumberIsRefusedAndApplySendsTheFields)
{
    ParameterPanel panel;
    panel.setConnected(true);
    auto *pfa = qobject_cast<QLineEdit *>(panel.fieldWidget("pfa"));
    ASSERT_NE(pfa, nullptr);
    pfa->selectAll();
    QTest::keyClicks(pfa, "often");
    EXPECT_FALSE(panel.applyEnabled());
    EXPECT_TRUE(panel.errorText().contains("not a number"));
    pfa->selectAll();
    QTest::keyClicks(pfa, "1e-3");
    EXPECT_TRUE(panel.applyEnabled());
    QSignalSpy apply(&panel, &ParameterPanel::applyRequested);
    QTest::keyClick(&panel, Qt::Key_Return, Qt::ControlModifier);
    auto *button = panel.findChild<QPushButton *>();
    (void)button;
    if (apply.isEmpty()) // the shortcut needs an active window; the button works anyway
        for (auto *b : panel.findChildren<QPushButton *>())
            if (b->text().contains("Apply"))
                b->click();
    ASSERT_EQ(apply.count(), 1);
    EXPECT_DOUBLE_EQ(apply.at(0).at(0).value<RadarConfig>().detector.falseAlarmProbability, 1e-3);
}

TEST(ParameterPanel, ServerConfigLoadsUnlessTheUserHasEdits)
{
    ParameterPanel panel;
    RadarConfig server;
    server.processing.padding = 2;
    panel.setServerConfig(server, 5);
    EXPECT_EQ(panel.model()->config().processing.padding, 2);
    EXPECT_EQ(qobject_cast<QSpinBox *>(panel.fieldWidget("padding"))->value(), 2);
    panel.model()->edit([](RadarConfig &c) { c.processing.padding = 6; });
    RadarConfig other;
    other.processing.padding = 3;
    panel.setServerConfig(other, 6);
    EXPECT_EQ(panel.model()->config().processing.padding, 6); // the user's edit survives
    panel.setServerAnswer(false, "-222 samples out of range");
    EXPECT_TRUE(panel.serverAnswer().contains("-222"));
}

TEST(DevicesPanel, ProducesProtocolCommands)
{
    EXPECT_EQ(DevicesPanel::panTiltCommand(10, -5), "PTU:PAN 10.000;:PTU:TILT -5.000");
    EXPECT_EQ(DevicesPanel::sweeperScanCommand(30, 4), "SWE:SCAN 30.000,4.000");
    DevicesPanel panel;
    QSignalSpy spy(&panel, &DevicesPanel::commandRequested);
    for (auto *b : panel.findChildren<QPushButton *>())
        if (b->text() == "Right")
            b->click();
    ASSERT_EQ(spy.count(), 1);
    EXPECT_EQ(spy.at(0).at(0).toString(), "PTU:PAN 1.000;:PTU:TILT 0.000");
    Frame f;
    f.pose = Pose{1.0f, 2.0f, 0.5f, 90.0f};
    panel.showFrame(f);
    EXPECT_TRUE(panel.poseText().contains("heading 90.0"));
}

// A looping drive's heading runs on past 360 (and below 0 turning back): the Devices dock reads
// it 0-360, as the Map dock does, through the same function.
TEST(DevicesPanel, HeadingReadsZeroTo360)
{
    EXPECT_DOUBLE_EQ(compassHeadingDeg(450.0), 90.0);
    EXPECT_DOUBLE_EQ(compassHeadingDeg(-90.0), 270.0);
    EXPECT_DOUBLE_EQ(compassHeadingDeg(720.0), 0.0);
    EXPECT_DOUBLE_EQ(compassHeadingDeg(359.5), 359.5);
    EXPECT_FALSE(std::signbit(compassHeadingDeg(-0.0)));
    EXPECT_FALSE(std::signbit(compassHeadingDeg(-360.0)));
    EXPECT_TRUE(std::isnan(compassHeadingDeg(std::nan(""))));
    DevicesPanel panel;
    Frame f;
    f.pose = Pose{1.0f, 2.0f, 0.5f, 540.0f};
    panel.showFrame(f);
    EXPECT_TRUE(panel.poseText().contains("heading 180.0")) << panel.poseText().toStdString();
    f.pose.headingDeg = -45.0f;
    panel.showFrame(f);
    EXPECT_TRUE(panel.poseText().contains("heading 315.0")) << panel.poseText().toStdString();
}

TEST(RecordingPanel, EmptyNoteIsRefusedAndRecordAsksForTheFile)
{
    RecordingPanel panel;
    QSignalSpy notes(&panel, &RecordingPanel::noteAdded);
    QSignalSpy record(&panel, &RecordingPanel::recordRequested);
    for (auto *b : panel.findChildren<QPushButton *>()) {
        if (b->text() == "Add")
            b->click();
        if (b->text() == "Record")
            b->click();
    }
    EXPECT_EQ(notes.count(), 0);
    ASSERT_EQ(record.count(), 1);
    EXPECT_EQ(record.at(0).at(0).toString(), panel.fileName());
    panel.setRecording(true, 2.5, 600);
    EXPECT_TRUE(panel.isRecording());
    EXPECT_DOUBLE_EQ(RecordingPanel::speedOfIndex(4), 4.0);
}

TEST(ConnectionPanel, BadAddressIsReportedAndNothingIsRequested)
{
    ConnectionModel model;
    ConnectionPanel panel(&model);
    QSignalSpy spy(&model, &ConnectionModel::connectRequested);
    panel.setAddress("nowhere");
    for (auto *b : panel.findChildren<QPushButton *>())
        if (b->text() == "Connect")
            b->click();
    EXPECT_EQ(spy.count(), 0);
    EXPECT_TRUE(panel.stateText().contains("HOST:PORT"));
    panel.setAddress("127.0.0.1:5025");
    for (auto *b : panel.findChildren<QPushButton *>())
        if (b->text() == "Connect")
            b->click();
    EXPECT_EQ(spy.count(), 1);
}

TEST(ParameterPanel, FalseAlarmProbabilityTakesTheUsersDecimalCommaAndTheCForm)
{
    const QLocale saved;
    QLocale::setDefault(QLocale(QLocale::Czech, QLocale::CzechRepublic));
    {
        ParameterPanel panel;
        auto *pfa = qobject_cast<QLineEdit *>(panel.fieldWidget("pfa"));
        ASSERT_NE(pfa, nullptr);
        pfa->selectAll();
        QTest::keyClicks(pfa, "1,5e-4");
        EXPECT_FALSE(panel.errorText().contains("not a number")) << panel.errorText().toStdString();
        EXPECT_DOUBLE_EQ(panel.model()->config().detector.falseAlarmProbability, 1.5e-4);
        pfa->selectAll();
        QTest::keyClicks(pfa, "2.5e-4");
        EXPECT_DOUBLE_EQ(panel.model()->config().detector.falseAlarmProbability, 2.5e-4);
    }
    QLocale::setDefault(saved);
}
