#include "connectionmodel.h"

#include <QSignalSpy>
#include <QTest>

#include <gtest/gtest.h>

using namespace radar::widgets;

TEST(ConnectionModel, ParsesAddressesAndNamesWhatIsWrong)
{
    QString host, error;
    quint16 port = 0;
    EXPECT_TRUE(ConnectionModel::parseAddress("127.0.0.1:5025", host, port, error));
    EXPECT_EQ(host, "127.0.0.1");
    EXPECT_EQ(port, 5025);
    EXPECT_TRUE(ConnectionModel::parseAddress(" [::1]:6000 ", host, port, error));
    EXPECT_EQ(host, "::1");
    EXPECT_FALSE(ConnectionModel::parseAddress("radar", host, port, error));
    EXPECT_TRUE(error.contains("HOST:PORT"));
    EXPECT_FALSE(ConnectionModel::parseAddress("radar:99999", host, port, error));
    EXPECT_TRUE(error.contains("1-65535"));
    EXPECT_FALSE(ConnectionModel::parseAddress("::1:5025", host, port, error));
    EXPECT_TRUE(error.contains("brackets"));
    EXPECT_EQ(port, 6000); // unchanged by the failures
}

TEST(ConnectionModel, LossRetriesWithGrowingDelayUntilConnected)
{
    ConnectionModel m;
    m.setRetryDelays(20, 60);
    QSignalSpy connects(&m, &ConnectionModel::connectRequested);
    m.connectTo("127.0.0.1", 5025, "secret");
    ASSERT_EQ(connects.count(), 1);
    EXPECT_EQ(connects.at(0).at(2).toString(), "secret");
    m.onLinkState(LinkState::Connected, {});
    EXPECT_TRUE(m.bannerText().isEmpty());
    m.onLinkState(LinkState::Lost, "remote closed");
    EXPECT_TRUE(m.retrying());
    EXPECT_TRUE(m.bannerText().contains("remote closed"));
    ASSERT_TRUE(connects.wait(1000));
    EXPECT_EQ(connects.count(), 2);
    EXPECT_EQ(m.nextRetryMs(), 40);
    m.onLinkState(LinkState::Refused, "connection refused");
    ASSERT_TRUE(connects.wait(1000));
    EXPECT_EQ(m.nextRetryMs(), 60); // capped
    m.onLinkState(LinkState::Connected, {});
    EXPECT_FALSE(m.retrying());
    EXPECT_EQ(m.nextRetryMs(), 20);
}

TEST(ConnectionModel, AuthenticationFailureAndDisconnectStopRetrying)
{
    ConnectionModel m;
    m.setRetryDelays(10, 10);
    QSignalSpy connects(&m, &ConnectionModel::connectRequested);
    QSignalSpy disconnects(&m, &ConnectionModel::disconnectRequested);
    m.connectTo("radar", 5025, "wrong");
    m.onLinkState(LinkState::AuthFailed, "-203 wrong token");
    EXPECT_FALSE(m.retrying());
    EXPECT_TRUE(m.bannerText().contains("token"));
    m.onLinkState(LinkState::Lost, "gone");
    EXPECT_TRUE(m.retrying());
    m.disconnectFrom();
    EXPECT_FALSE(m.retrying());
    EXPECT_EQ(disconnects.count(), 1);
    QTest::qWait(50);
    EXPECT_EQ(connects.count(), 1);
    m.onLinkState(LinkState::Lost, "gone");
    EXPECT_FALSE(m.retrying()); // not wanted any more
    EXPECT_TRUE(m.bannerText().isEmpty());
}
