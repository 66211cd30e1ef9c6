#include "recording.h"

#include "configjson.h"
#include "recorder.h"

#include "radar/version.h"

#include <QCoreApplication>
#include <QFileInfo>

#include <nlohmann/json.hpp>

#include <chrono>

namespace radar::workbench {
namespace {
QString tr(const char *text) { return QCoreApplication::translate("radar::workbench::Recording", text); }
std::uint64_t nowNs()
{
    return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                          std::chrono::system_clock::now().time_since_epoch())
                                          .count());
}
} // namespace

Recording::Recording() = default;
Recording::~Recording() { stop(); }

bool Recording::start(const QString &path, const QString &identity, const QString &source, QString &error)
{
    if (active()) {
        error = tr("A recording is already running; stop it first");
        return false;
    }
    if (QFileInfo::exists(path)) {
        error = tr("%1 exists already; recordings are never overwritten, choose another name").arg(path);
        return false;
    }
    auto recorder = std::make_unique<recording::Recorder>();
    recording::SessionInfo info;
    info.softwareVersion = radar::kVersion;
    info.idn = identity.toStdString();
    info.source = source.toStdString();
    if (!recorder->create(path.toStdString(), info)) {
        error = tr("Cannot record to %1: %2").arg(path, QString::fromStdString(recorder->lastError()));
        return false;
    }
    for (const auto &[id, c] : m_configs)
        recorder->addConfig(id, c.json, c.derivedJson);
    m_recorder = std::move(recorder);
    m_path = path;
    m_clock.start();
    m_lastSeq = -1;
    m_error.clear();
    return true;
}

void Recording::stop()
{
    if (!m_recorder)
        return;
    m_lastSeconds = seconds();
    m_lastFrames = m_recorder->framesWritten();
    m_recorder->close();
    m_recorder.reset();
}

bool Recording::active() const { return m_recorder && !m_recorder->failed(); }
double Recording::seconds() const { return m_recorder ? m_clock.elapsed() / 1000.0 : m_lastSeconds; }
quint64 Recording::frames() const { return m_recorder ? m_recorder->framesWritten() : m_lastFrames; }

void Recording::addConfig(const RadarConfig &config, quint32 configId, const DerivedParams &derived)
{
    Config c{toJson(config, configId).dump(), toJson(derived).dump()};
    m_configs[configId] = c;
    if (m_recorder && !m_recorder->hasConfig(configId))
        m_recorder->addConfig(configId, c.json, c.derivedJson);
}

void Recording::write(const std::vector<Frame> &frames)
{
    if (!m_recorder)
        return;
    for (const Frame &f : frames) {
        if (!m_recorder->hasConfig(f.configId))
            continue; // its configuration has not arrived yet; the recorder refuses such frames
        if (!m_recorder->writeFrame(f))
            m_error = QString::fromStdString(m_recorder->failed() ? m_recorder->error() : m_recorder->lastError());
    }
    if (m_recorder->failed()) {
        m_error = QString::fromStdString(m_recorder->error());
        stop();
    }
}

bool Recording::addNote(const QString &text, QString &error)
{
    if (!m_recorder) {
        error = tr("Notes go into a recording; start recording first");
        return false;
    }
    recording::AnnotationRecord a;
    a.tNs = nowNs();
    a.kind = "note";
    a.text = text.toStdString();
    if (!m_recorder->addAnnotation(a)) {
        error = QString::fromStdString(m_recorder->lastError());
        return false;
    }
    return true;
}

} // namespace radar::workbench
