#pragma once
// Asks the connected server how old its pose is (POSE:AGE?, docs/protocol.md) a few times a
// second while a map is fed, and hands the answer to the map's pose health: frames carry the
// last pose the server got, so a parked robot's repeated pose and a localisation that stopped
// look the same in them. A server that does not know the query is asked no more until the next
// connection, and the pose health falls back to watching the pose change.

#include "radarclient.h"

#include <QObject>
#include <QTimer>

#include <functional>
#include <optional>

namespace radar::workbench {

class PoseAgePoller : public QObject {
    Q_OBJECT
public:
    static constexpr int kIntervalMs = 250;
    // `deliver` gets each answer: seconds, or nothing for NAN (no pose given yet).
    using Deliver = std::function<void(std::optional<double> ageS)>;
    PoseAgePoller(client::RadarClient *client, Deliver deliver, QObject *parent = nullptr);

    void setEnabled(bool on); // while a map is fed
    bool supported() const { return m_supported; }
    void poll();              // one query now (the timer's slot; tests call it)

    // "1.234" -> 1.234, "NAN" -> nothing; false for anything else.
    static bool parseAnswer(const QByteArray &answer, std::optional<double> &ageS);

private:
    void onState(client::RadarClient::State state);

    client::RadarClient *m_client;
    Deliver m_deliver;
    QTimer m_timer;
    bool m_supported = true;
    bool m_inFlight = false;
};

} // namespace radar::workbench
