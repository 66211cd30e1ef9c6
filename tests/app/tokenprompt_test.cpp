// A server started with a token and a workbench started without one: the workbench asks in a
// password dialog, says so when the token is wrong and asks again, and connects with the right one.
#include "mainwindow.h"
#include "session.h"
#include "tokenprompt.h"

#include "radarserver.h"

#include <QInputDialog>
#include <QLineEdit>
#include <QTemporaryFile>

#include "waitfor.h"

#include <gtest/gtest.h>

using namespace radar;
using namespace radar::workbench;
using radar::test::waitFor;

namespace {
struct TokenServer {
    TokenServer()
    {
        EXPECT_TRUE(file.open());
        file.write("tok-123\n");
        file.flush();
        server::ServerOptions o;
        o.backend = "fake";
        o.host = "127.0.0.1";
        o.port = 0;
        o.quiet = true;
        o.tokenFile = file.fileName().toStdString();
        srv = std::make_unique<server::RadarServer>(o);
        std::string error;
        EXPECT_TRUE(srv->start(error)) << error;
    }
    Options options(const QString &token = {}) const
    {
        Options o;
        o.source = Options::Source::Connect;
        o.port = srv->port();
        o.token = token;
        return o;
    }
    QTemporaryFile file;
    std::unique_ptr<server::RadarServer> srv;
};

bool connected(Session &s)
{
    return s.client()->state() == client::RadarClient::State::Connected && s.serverConfig().has_value();
}
} // namespace

TEST(TokenPrompt, AsksWhenTheServerWantsATokenAndAgainWhenItIsWrong)
{
    TokenServer server;
    Session session;
    QString error;
    ASSERT_TRUE(session.start(server.options(), error)) << error.toStdString();
    MainWindow window(&session);
    window.show();
    QInputDialog *dialog = window.tokenPrompt()->dialog();
    ASSERT_TRUE(waitFor([&] { return dialog->isVisible(); }, 5000)) << session.connection()->stateText().toStdString();
    EXPECT_EQ(dialog->textEchoMode(), QLineEdit::Password) << "the token is not shown";
    EXPECT_TRUE(dialog->labelText().contains("needs a token")) << dialog->labelText().toStdString();

    dialog->setTextValue("wrong");
    dialog->accept();
    ASSERT_TRUE(waitFor([&] { return dialog->isVisible() && dialog->labelText().contains("refused"); }, 5000))
        << "a wrong token says so and asks again: " << dialog->labelText().toStdString();
    EXPECT_TRUE(dialog->textValue().isEmpty()) << "the wrong token is not offered again";
    EXPECT_FALSE(connected(session));

    dialog->setTextValue("tok-123");
    dialog->accept();
    EXPECT_TRUE(waitFor([&] { return connected(session); }, 5000)) << session.connection()->stateText().toStdString();
    EXPECT_FALSE(dialog->isVisible());
    session.stop();
}

TEST(TokenPrompt, ATokenFromTheFileConnectsWithoutAsking)
{
    TokenServer server;
    Session session;
    QString error;
    ASSERT_TRUE(session.start(server.options("tok-123"), error)) << error.toStdString();
    MainWindow window(&session);
    window.show();
    EXPECT_TRUE(waitFor([&] { return connected(session); }, 5000)) << session.connection()->stateText().toStdString();
    EXPECT_FALSE(window.tokenPrompt()->dialog()->isVisible());
    session.stop();
}
