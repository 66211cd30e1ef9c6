// Under a Czech locale (decimal comma) the workbench's built-in server and the GUI's number
// fields still speak the C locale on the wire: `12.5` is 12.5, JSON prints '.', and a value
// typed with the locale's comma reaches the server as the same number.
#include "mainwindow.h"
#include "session.h"

#include "parameterpanel.h"

#include <QDoubleSpinBox>
#include <QLocale>
#include <QPushButton>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTest>

#include "waitfor.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <clocale>
#include <cstdio>
#include <string>

using namespace radar;
using namespace radar::workbench;
using radar::test::waitFor;

namespace {

// Switches the C library and Qt to Czech for one test, as QApplication does from LANG/LC_ALL
// when the workbench starts in a Czech session, and back afterwards.
class CzechLocale : public ::testing::Test {
protected:
    void SetUp() override
    {
        m_savedC = std::setlocale(LC_ALL, nullptr);
        m_savedQt = QLocale();
        ASSERT_NE(std::setlocale(LC_ALL, "cs_CZ.UTF-8"), nullptr) << "the cs_CZ.UTF-8 locale is missing; scripts/install-deps.sh generates it";
        QLocale::setDefault(QLocale(QLocale::Czech, QLocale::CzechRepublic));
        char text[16];
        std::snprintf(text, sizeof text, "%.1f", 12.5);
        ASSERT_STREQ(text, "12,5") << "the C library prints with a decimal comma now";
    }
    void TearDown() override
    {
        std::setlocale(LC_ALL, m_savedC.c_str());
        QLocale::setDefault(m_savedQt);
    }

    std::string m_savedC;
    QLocale m_savedQt;
};

struct Answer {
    bool ok = false;
    QByteArray text;
    QString error;
};

Answer ask(client::RadarClient *c, const QString &query)
{
    Answer a;
    bool done = false;
    c->query(query, [&](bool ok, const QByteArray &text, const QString &error) {
        a = {ok, text, error};
        done = true;
    });
    waitFor([&] { return done; }, 5000);
    return a;
}

// Commands answer only errors: one SYST:ERR? after it says whether it was taken.
QByteArray commandError(client::RadarClient *c, const QString &command)
{
    c->sendCommand(command);
    return ask(c, QStringLiteral("SYST:ERR?")).text;
}

// A number as the C locale reads it, whatever the process' locale (from_chars never looks).
double cNumber(const QByteArray &text)
{
    bool ok = false;
    const double v = QLocale::c().toDouble(QString::fromLatin1(text), &ok);
    EXPECT_TRUE(ok) << "not a C-locale number: " << text.toStdString();
    return v;
}

// A JSON answer, checked to print no decimal comma (JSON has none: "3,5" would be two values).
nlohmann::json json(client::RadarClient *c, const char *query)
{
    const Answer a = ask(c, query);
    EXPECT_TRUE(a.ok) << query << ": " << a.error.toStdString();
    EXPECT_FALSE(QString::fromLatin1(a.text).contains(QRegularExpression("\\d,\\d"))) << query << " prints a decimal comma: " << a.text.toStdString();
    const auto j = nlohmann::json::parse(a.text.toStdString(), nullptr, false);
    EXPECT_TRUE(j.is_object()) << query << ": " << a.text.toStdString();
    return j;
}

bool startBuiltIn(Session &session)
{
    QString error;
    EXPECT_TRUE(session.start(Options{}, error)) << error.toStdString();
    return waitFor([&] { return session.serverConfig().has_value(); }, 15000);
}

} // namespace

TEST_F(CzechLocale, TheBuiltInServerReadsAndPrintsNumbersWithAPoint)
{
    Session session;
    ASSERT_TRUE(startBuiltIn(session)) << session.connection()->stateText().toStdString();
    client::RadarClient *c = session.client();

    EXPECT_EQ(commandError(c, "CONF:DET:THR -42.5"), "0,\"No error\"");
    EXPECT_EQ(ask(c, "CONF:DET:THR?").text, "-42.5") << "12.5 is not read as 12, nor printed as 12,5";
    EXPECT_EQ(commandError(c, "CONF:DDS:BWID 125.5e6"), "0,\"No error\"");
    EXPECT_EQ(ask(c, "CONF:DDS:STEP?").text, "40") << "round(125.5e6 / (512 * 6103.515625))";
    const double bw = cNumber(ask(c, "CONF:DDS:BWID?").text);
    EXPECT_GE(bw, 125e6);
    EXPECT_LE(bw, 125.5e6);

    const nlohmann::json all = json(c, "CONF:ALL?");
    ASSERT_TRUE(all.is_object());
    EXPECT_DOUBLE_EQ(all["threshold_db"].get<double>(), -42.5);
    EXPECT_DOUBLE_EQ(all["bandwidth_hz"].get<double>(), bw);
    const nlohmann::json derived = json(c, "CONF:DER?");
    ASSERT_TRUE(derived.is_object());
    EXPECT_DOUBLE_EQ(derived["bandwidth_hz"].get<double>(), 40 * 512 * 6103.515625) << "the real bandwidth after STEP rounding";
    EXPECT_GT(derived["bin_m"].get<double>(), 0.0);
    session.stop();
}

TEST_F(CzechLocale, ANumberTypedWithTheDecimalCommaReachesTheServerAsTheSameNumber)
{
    Session session;
    ASSERT_TRUE(startBuiltIn(session)) << session.connection()->stateText().toStdString();
    MainWindow window(&session);
    window.show();
    auto *bw = qobject_cast<QDoubleSpinBox *>(window.parameters()->fieldWidget("bandwidth_hz"));
    ASSERT_NE(bw, nullptr);
    bw->selectAll();
    QTest::keyClicks(bw, "156,25"); // MHz, 50 steps of 3.125 MHz: the server keeps it exactly
    EXPECT_DOUBLE_EQ(window.parameters()->model()->config().dds.bandwidthHz, 156.25e6);
    QSignalSpy applied(&session, &Session::applyFinished);
    QPushButton *apply = nullptr;
    for (auto *b : window.parameters()->findChildren<QPushButton *>())
        if (b->objectName() == QLatin1String("apply") || b->text().remove('&') == QLatin1String("Apply") || b->text().remove('&') == QString::fromUtf8("Použít"))
            apply = b;
    ASSERT_NE(apply, nullptr);
    ASSERT_TRUE(apply->isEnabled());
    apply->click();
    ASSERT_TRUE(applied.wait(10000));
    EXPECT_TRUE(applied.at(0).at(0).toBool()) << applied.at(0).at(1).toString().toStdString();
    const Answer all = ask(session.client(), "CONF:ALL?");
    const auto j = nlohmann::json::parse(all.text.toStdString(), nullptr, false);
    ASSERT_TRUE(j.is_object()) << all.text.toStdString();
    EXPECT_DOUBLE_EQ(j["bandwidth_hz"].get<double>(), 156.25e6);
    EXPECT_EQ(ask(session.client(), "CONF:DDS:STEP?").text, "50");
    session.stop();
}
