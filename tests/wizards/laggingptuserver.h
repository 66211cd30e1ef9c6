#pragma once
// A scripted SCPI server with a pan-tilt unit that says it has arrived (*OPC? answers 1 at once)
// while the frames show it elsewhere: it reports the commanded angles only `lagFrames` frames
// after the command, or never (lagFrames < 0). The real simulator's unit cannot be made to lie,
// and this is the case the device API must catch. It answers only what RadarDevices::movePanTilt
// and RadarClient's connection need; every other query fails with -113.

#include "framecodec.h"

#include <QByteArray>
#include <QTcpServer>
#include <QTcpSocket>

namespace radar::test {

class LaggingPtuServer : public QObject {
public:
    int lagFrames = -1;
    int framesServed = 0;

    LaggingPtuServer()
    {
        m_server.listen(QHostAddress::LocalHost, 0);
        connect(&m_server, &QTcpServer::newConnection, this, [this] { accept(); });
    }
    quint16 port() const { return m_server.serverPort(); }

private:
    void accept()
    {
        while (QTcpSocket *s = m_server.nextPendingConnection())
            connect(s, &QTcpSocket::readyRead, this, [this, s] { serve(s); });
    }

    void serve(QTcpSocket *s)
    {
        while (s->canReadLine()) {
            QByteArray line = s->readLine().trimmed();
            const bool suffix = line.endsWith(";:SYST:ERR?");
            if (suffix)
                line.chop(11);
            s->write(answer(line, suffix));
        }
    }

    QByteArray answer(const QByteArray &line, bool suffix)
    {
        static const QByteArray ok = "0,\"No error\"\n";
        const QByteArray tail = suffix ? ok : QByteArray();
        if (line == "*IDN?")
            return "Fake,Lambda-SIM,0,test\n" + tail;
        if (line == "*OPC?")
            return "1\n" + tail;
        if (line.startsWith("PTU:PAN ") || line.startsWith("PTU:TILT ")) {
            (line.startsWith("PTU:PAN ") ? m_pan : m_tilt) = line.mid(line.indexOf(' ') + 1).toDouble();
            m_sinceCommand = 0;
            return tail;
        }
        if (line == "MEAS:IF?" || line.startsWith("FETC:IF? "))
            return frameBlock() + tail;
        if (!line.endsWith('?'))
            return tail;
        return "-113,\"Undefined header\"\n";
    }

    QByteArray frameBlock()
    {
        Frame f;
        f.seq = static_cast<std::uint64_t>(++framesServed);
        f.ifCodes.assign(64, 0);
        if (lagFrames >= 0 && m_sinceCommand++ >= lagFrames) {
            m_reportedPan = m_pan;
            m_reportedTilt = m_tilt;
        }
        f.panDeg = static_cast<float>(m_reportedPan);
        f.tiltDeg = static_cast<float>(m_reportedTilt);
        const std::vector<std::uint8_t> bytes = encodeFrame(f);
        const QByteArray length = QByteArray::number(static_cast<qsizetype>(bytes.size()));
        return "#" + QByteArray::number(length.size()) + length +
               QByteArray(reinterpret_cast<const char *>(bytes.data()), static_cast<qsizetype>(bytes.size())) + "\n";
    }

    QTcpServer m_server;
    double m_pan = 0, m_tilt = 0, m_reportedPan = 0, m_reportedTilt = 0;
    int m_sinceCommand = 0;
};

} // namespace radar::test
