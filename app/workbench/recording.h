#pragma once
// The record button's backend: frames as they arrive, with their configurations, into a
// recording file through the core's Recorder; notes become annotations.

#include "framesink.h"

#include <QElapsedTimer>
#include <QString>

#include <map>
#include <memory>
#include <vector>

namespace radar::recording {
class Recorder;
}

namespace radar::workbench {

class Recording : public widgets::FrameSink {
public:
    Recording();
    ~Recording() override;

    bool start(const QString &path, const QString &identity, const QString &source, QString &error);
    void stop();
    bool active() const;
    double seconds() const;
    quint64 frames() const;
    QString path() const { return m_path; }
    QString lastError() const { return m_error; }

    // Kept while idle too, so a recording started later knows the configuration in use.
    void addConfig(const RadarConfig &config, quint32 configId, const DerivedParams &derived);
    void write(const std::vector<Frame> &frames);
    bool addNote(const QString &text, QString &error);

    // As one of the session's sinks: configurations and frames as they arrive.
    void setConfiguration(const RadarConfig &config, std::uint32_t configId, const DerivedParams &derived) override
    {
        addConfig(config, configId, derived);
    }
    void pushFrames(const std::vector<Frame> &frames) override { write(frames); }

private:
    struct Config {
        std::string json, derivedJson;
    };
    std::unique_ptr<recording::Recorder> m_recorder;
    std::map<quint32, Config> m_configs;
    QElapsedTimer m_clock;
    double m_lastSeconds = 0;
    quint64 m_lastFrames = 0;
    QString m_path;
    QString m_error;
    std::int64_t m_lastSeq = -1;
};

} // namespace radar::workbench
