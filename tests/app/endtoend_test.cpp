// End to end on the built-in simulator: the workbench's wiring and main window, a bandwidth
// typed into the parameter panel and applied, checked against the server and the frames.
#include "mainwindow.h"
#include "session.h"

#include "parameterpanel.h"

#include "radarserver.h"

#include <QDoubleSpinBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>

#include "waitfor.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace radar;
using namespace radar::workbench;

namespace {
using radar::test::waitFor;

nlohmann::json queryJson(client::RadarClient *c, const QString &query)
{
    nlohmann::json out;
    bool done = false;
    c->query(query, [&](bool ok, const QByteArray &answer, const QString &) {
        if (ok)
            out = nlohmann::json::parse(answer.toStdString(), nullptr, false);
        done = true;
    });
    waitFor([&] { return done; }, 5000);
    return out;
}

QPushButton *button(QWidget *root, const QString &text)
{
    for (auto *b : root->findChildren<QPushButton *>())
        if (b->text().remove('&') == text)
            return b;
    return nullptr;
}
} // namespace

TEST(EndToEnd, BandwidthAppliedInThePanelReachesServerAndFrames)
{
    Session session;
    Options options;
    QString error;
    ASSERT_TRUE(session.start(options, error)) << error.toStdString();
    MainWindow window(&session);
    window.show();
    ASSERT_TRUE(waitFor([&] { return session.data()->framesIngested() > 5 && session.serverConfig().has_value(); }, 15000))
        << session.connection()->stateText().toStdString();
    const quint32 before = session.serverConfigId();
    EXPECT_EQ(session.data()->configId(), before);

    auto *bw = qobject_cast<QDoubleSpinBox *>(window.parameters()->fieldWidget("bandwidth_hz"));
    ASSERT_NE(bw, nullptr);
    bw->selectAll();
    QTest::keyClicks(bw, "125");
    EXPECT_DOUBLE_EQ(window.parameters()->model()->config().dds.bandwidthHz, 125e6);
    QSignalSpy applied(&session, &Session::applyFinished);
    QPushButton *apply = button(window.parameters(), "Apply");
    ASSERT_NE(apply, nullptr);
    ASSERT_TRUE(apply->isEnabled());
    apply->click();
    ASSERT_TRUE(applied.wait(10000));
    EXPECT_TRUE(applied.at(0).at(0).toBool()) << applied.at(0).at(1).toString().toStdString();

    const nlohmann::json all = queryJson(session.client(), "CONF:ALL?");
    ASSERT_TRUE(all.is_object());
    EXPECT_DOUBLE_EQ(all["bandwidth_hz"].get<double>(), 125e6);
    const auto after = all["config_id"].get<quint32>();
    EXPECT_GT(after, before);
    EXPECT_EQ(session.serverConfigId(), after);

    // New frames carry the new config_id, and the plots' data is processed with it.
    ASSERT_TRUE(waitFor([&] { return session.data()->newestFrame().configId == after; }, 10000));
    EXPECT_EQ(session.data()->configId(), after);
    RadarConfig expected;
    expected.dds.bandwidthHz = 125e6;
    EXPECT_NEAR(session.data()->derived().bandwidthHz, derive(expected).bandwidthHz, 1.0);
    EXPECT_TRUE(window.parameters()->serverAnswer().contains(QString::number(after)));
    session.stop();
}

TEST(EndToEnd, ARefusedApplyIsShownInWordsAndChangesNothing)
{
    Session session;
    QString error;
    ASSERT_TRUE(session.start(Options{}, error)) << error.toStdString();
    MainWindow window(&session);
    ASSERT_TRUE(waitFor([&] { return session.serverConfig().has_value(); }, 15000));
    const quint32 before = session.serverConfigId();
    // The panel would not let this through (Apply is disabled); another client or a script
    // could, so the session's path for a refusal is tested with it directly.
    RadarConfig bad = *session.serverConfig();
    bad.adc.samples = 8000; // x divider 8 > 16384
    QSignalSpy applied(&session, &Session::applyFinished);
    session.apply(bad);
    // The client may refuse it at once, before the event loop runs.
    ASSERT_TRUE(applied.count() > 0 || applied.wait(10000));
    EXPECT_FALSE(applied.at(0).at(0).toBool());
    EXPECT_TRUE(applied.at(0).at(1).toString().contains("16384")) << applied.at(0).at(1).toString().toStdString();
    const nlohmann::json all = queryJson(session.client(), "CONF:ALL?");
    EXPECT_EQ(all["config_id"].get<quint32>(), before);
    session.stop();
}

TEST(EndToEnd, LosingTheServerShowsABannerAndRetries)
{
    server::ServerOptions so;
    so.port = 0;
    so.quiet = true;
    auto server = std::make_unique<server::RadarServer>(so);
    std::string why;
    ASSERT_TRUE(server->start(why)) << why;
    Session session;
    Options options;
    options.source = Options::Source::Connect;
    options.port = server->port();
    QString error;
    ASSERT_TRUE(session.start(options, error));
    MainWindow window(&session);
    ASSERT_TRUE(waitFor([&] { return session.connection()->state() == widgets::LinkState::Connected; }, 15000));
    EXPECT_TRUE(window.bannerText().isEmpty());
    server->stop();
    ASSERT_TRUE(waitFor([&] { return !window.bannerText().isEmpty(); }, 10000));
    EXPECT_TRUE(window.bannerText().contains("Retrying"));
    EXPECT_TRUE(session.connection()->wanted());
    session.stop();
}

TEST(EndToEnd, DeviceCommandsMoveThePanTiltOrSayWhyNot)
{
    Session session;
    QString error;
    ASSERT_TRUE(session.start(Options{}, error)) << error.toStdString();
    ASSERT_TRUE(waitFor([&] { return session.data()->framesIngested() > 2; }, 15000));
    QSignalSpy finished(&session, &Session::deviceCommandFinished);
    session.sendDeviceCommand("PTU:PAN 1000");
    ASSERT_TRUE(finished.wait(10000));
    EXPECT_FALSE(finished.at(0).at(0).toBool());
    EXPECT_TRUE(finished.at(0).at(1).toString().contains("-222")) << finished.at(0).at(1).toString().toStdString();
    QTest::qWait(200);
    EXPECT_EQ(finished.count(), 1); // no "done" after the failure
    session.sendDeviceCommand("PTU:PAN 12.5");
    ASSERT_TRUE(finished.wait(15000));
    EXPECT_TRUE(finished.at(1).at(0).toBool()) << finished.at(1).at(1).toString().toStdString();
    // *OPC? waited for the motion: frames from now on carry the new pan angle.
    ASSERT_TRUE(waitFor([&] { return std::abs(session.data()->newestFrame().panDeg - 12.5f) < 0.01f; }, 5000))
        << session.data()->newestFrame().panDeg;
    session.stop();
}

TEST(EndToEnd, ASettingTheRadarDidNotTakeIsNamed)
{
    Session session;
    QString error;
    ASSERT_TRUE(session.start(Options{}, error)) << error.toStdString();
    ASSERT_TRUE(waitFor([&] { return session.serverConfig().has_value(); }, 15000));
    RadarConfig c = *session.serverConfig();
    c.processing.padding = 2;
    c.detector.guardCells = 4; // not among the commands the client sends today
    QSignalSpy applied(&session, &Session::applyFinished);
    session.apply(c);
    ASSERT_TRUE(applied.count() > 0 || applied.wait(10000));
    const bool ok = applied.at(0).at(0).toBool();
    const QString text = applied.at(0).at(1).toString();
    EXPECT_TRUE(ok) << text.toStdString();
    if (session.serverConfig()->detector.guardCells != 4) {
        // The server has no command for it: the answer says so, and the workbench's own
        // processing uses it for the frames from now on.
        EXPECT_TRUE(text.contains("guard_cells") && text.contains("own processing")) << text.toStdString();
    }
    ASSERT_TRUE(waitFor([&] { return session.data()->newestFrame().configId == session.serverConfigId(); }, 10000));
    EXPECT_EQ(session.data()->config().detector.guardCells, 4);
    EXPECT_EQ(session.serverConfig()->processing.padding, 2);
    session.stop();
}
