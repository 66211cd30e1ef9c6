#include "statusindicators.h"

#include <QLabel>
#include <QStatusBar>

#include <chrono>

namespace radar::workbench {

StatusIndicators::StatusIndicators(QStatusBar *bar)
    : QObject(bar)
    , m_source(new QLabel(bar))
    , m_fpsLabel(new QLabel(bar))
    , m_dropped(new QLabel(bar))
    , m_latency(new QLabel(bar))
    , m_config(new QLabel(bar))
    , m_recording(new QLabel(bar))
{
    bar->addWidget(m_source, 1);
    // A long source (a scene's or a recording's file name) gives way on a small screen.
    m_source->setMinimumWidth(1);
    m_source->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    for (QLabel *l : {m_fpsLabel, m_dropped, m_latency, m_config, m_recording})
        bar->addPermanentWidget(l);
    m_fpsLabel->setToolTip(tr("Frames received per second / plot repaints per second"));
    m_dropped->setToolTip(tr("Frames lost in transit (gaps in seq) since connecting"));
    m_latency->setToolTip(tr("From the start of the acquisition to the plot showing it"));
    m_config->setToolTip(tr("Configuration the newest frame was taken with"));
    m_clock.start();
    update(0, 0, 0, 0, false, 0);
}

void StatusIndicators::setSource(const QString &text)
{
    m_source->setText(text);
    m_source->setToolTip(text);
}

void StatusIndicators::notePainted(std::uint64_t acquisitionNs)
{
    const auto now = static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                                    std::chrono::system_clock::now().time_since_epoch())
                                                    .count());
    if (acquisitionNs == 0 || acquisitionNs > now)
        return; // a replay's old timestamps or a clock step say nothing about latency
    const double ms = static_cast<double>(now - acquisitionNs) * 1e-6;
    if (ms > 60000)
        return;
    // Smoothed a little so the number can be read.
    m_latencyMs = m_latencyMs < 0 ? ms : m_latencyMs + 0.1 * (ms - m_latencyMs);
}

void StatusIndicators::update(std::uint64_t framesIngested, std::uint64_t framesMissed, std::uint64_t paints,
                              quint32 configId, bool recording, double recordingS)
{
    const qint64 ms = m_clock.elapsed();
    const double dt = (ms - m_lastMs) / 1000.0;
    if (dt >= 0.2) {
        const auto frames = framesIngested >= m_lastFrames ? framesIngested - m_lastFrames : framesIngested;
        m_fps = frames / dt;
        m_paintFps = (paints - m_lastPaints) / dt;
        m_lastFrames = framesIngested;
        m_lastPaints = paints;
        m_lastMs = ms;
    }
    m_fpsLabel->setText(tr("%1 frames/s, %2 paints/s").arg(m_fps, 0, 'f', 0).arg(m_paintFps, 0, 'f', 0));
    m_dropped->setText(tr("dropped %1").arg(framesMissed));
    m_latency->setText(m_latencyMs < 0 ? tr("latency -") : tr("latency %1 ms").arg(m_latencyMs, 0, 'f', 1));
    m_config->setText(tr("config_id %1").arg(configId));
    m_recording->setText(recording ? tr("REC %1 s").arg(recordingS, 0, 'f', 0) : tr("not recording"));
    m_recording->setStyleSheet(recording ? QStringLiteral("color: white; background: #c00000; padding: 0 4px;") : QString());
}

QString StatusIndicators::text() const
{
    return QStringList{m_source->text(), m_fpsLabel->text(), m_dropped->text(), m_latency->text(), m_config->text(),
                       m_recording->text()}
        .join(QStringLiteral(" | "));
}

} // namespace radar::workbench
