#include "replaycontroller.h"

#include "configjson.h"
#include "jsonparse.h"
#include "replaysource.h"

#include <nlohmann/json.hpp>

namespace radar::workbench {
namespace {
// Frames handed over per tick at most: a 4x replay of a fast recording must not stall the GUI.
constexpr int kMaxFramesPerTick = 512;
constexpr int kTickMs = 5;
} // namespace

ReplayController::ReplayController(widgets::FrameSink *sink, QObject *parent)
    : QObject(parent)
    , m_sink(sink)
{
    connect(&m_timer, &QTimer::timeout, this, &ReplayController::pump);
}

ReplayController::~ReplayController() = default;

bool ReplayController::open(const QString &path, QString &error)
{
    auto source = std::make_unique<recording::ReplaySource>();
    std::string why;
    if (!source->open(path.toStdString(), why)) {
        error = tr("Cannot replay %1: %2").arg(path, QString::fromStdString(why));
        return false;
    }
    if (source->frameCount() == 0) {
        error = tr("%1 holds no frames to replay").arg(path);
        return false;
    }
    m_source = std::move(source);
    m_path = path;
    m_announced.clear();
    m_timer.start(kTickMs);
    return true;
}

bool ReplayController::announceConfig(std::uint32_t configId)
{
    if (m_announced.count(configId))
        return true;
    const recording::ConfigRecord *record = m_source->config(configId);
    if (!record)
        return false;
    nlohmann::json json;
    std::string error;
    if (!parseJson(record->json, json, error))
        return false;
    if (json.is_object()) {
        json.erase("config_id");
        json.erase("step");
    }
    RadarConfig config;
    if (!fromJson(json, RadarConfig{}, config).empty())
        return false;
    m_sink->setConfiguration(config, configId, derive(config));
    m_announced.insert(configId);
    return true;
}

void ReplayController::pump()
{
    if (!m_source)
        return;
    std::vector<Frame> batch;
    Frame frame;
    while (static_cast<int>(batch.size()) < kMaxFramesPerTick && m_source->poll(frame)) {
        if (!announceConfig(frame.configId)) {
            emit failed(tr("Frame %1 refers to config_id %2, which the recording does not describe; skipped")
                            .arg(frame.seq)
                            .arg(frame.configId));
            continue;
        }
        batch.push_back(std::move(frame));
    }
    if (!batch.empty())
        m_sink->pushFrames(batch);
    if (!m_source->error().empty()) {
        emit failed(QString::fromStdString(m_source->error()));
        m_timer.stop();
    }
    // The timeline does not need 200 updates a second.
    if (++m_ticks % 20 == 0)
        emit progressed(position(), positionText());
}

void ReplayController::setPlaying(bool play)
{
    if (!m_source)
        return;
    play ? m_source->play() : m_source->pause();
}

void ReplayController::setSpeed(double factor)
{
    if (!m_source)
        return;
    // 0: as fast as the sinks take the frames (a whole recording mapped in seconds).
    m_source->setAsFastAsPossible(factor == 0);
    if (factor != 0 && !m_source->setSpeed(factor))
        emit failed(QString::fromStdString(m_source->lastError()));
}

void ReplayController::setLoop(bool loop)
{
    if (m_source)
        m_source->setLoop(loop);
}

void ReplayController::seek(double fraction)
{
    if (!m_source)
        return;
    const quint64 n = m_source->frameCount();
    const auto index = static_cast<std::uint64_t>(std::clamp(fraction, 0.0, 1.0) * static_cast<double>(n - 1));
    m_source->seekIndex(index);
}

double ReplayController::position() const
{
    if (!m_source || m_source->frameCount() < 2)
        return 0;
    return static_cast<double>(m_source->position()) / static_cast<double>(m_source->frameCount() - 1);
}

QString ReplayController::serverIdentity() const
{
    return m_source ? QString::fromStdString(m_source->session().idn) : QString();
}

QString ReplayController::recordedSource() const
{
    return m_source ? QString::fromStdString(m_source->session().source) : QString();
}

quint64 ReplayController::frameCount() const { return m_source ? m_source->frameCount() : 0; }

QString ReplayController::positionText() const
{
    if (!m_source)
        return {};
    QString text = tr("frame %1 of %2").arg(m_source->position()).arg(m_source->frameCount());
    if (m_source->paused())
        text += tr(", paused");
    else if (m_source->atEnd())
        text += tr(", at the end");
    return text;
}

} // namespace radar::workbench
