#include "benchmark.h"

#include "mainwindow.h"
#include "mapdock.h"
#include "mapfeeder.h"
#include "session.h"

#include "mapview.h"

#include "livedata.h"
#include "waterfallview.h"

#include <QCoreApplication>
#include <QString>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <sys/resource.h>

namespace radar::workbench {
namespace {
constexpr int kPadding = 8;
constexpr int kHistory = 2000;
constexpr double kStartTimeoutS = 20.0;

double threadCpuSeconds()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + ts.tv_nsec * 1e-9;
}

double processCpuSeconds()
{
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    auto s = [](const timeval &t) { return static_cast<double>(t.tv_sec) + t.tv_usec * 1e-6; };
    return s(u.ru_utime) + s(u.ru_stime);
}
} // namespace

Benchmark::Benchmark(Session *session, MainWindow *window, double seconds, QObject *parent)
    : QObject(parent)
    , m_session(session)
    , m_window(window)
    , m_seconds(seconds)
{
    connect(&m_poll, &QTimer::timeout, this, &Benchmark::poll);
}

void Benchmark::start()
{
    m_window->waterfallView()->setHistory(kHistory);
    m_clock.start();
    m_poll.start(50);
}

Benchmark::Sample Benchmark::sample() const
{
    Sample s;
    s.wallS = m_clock.elapsed() / 1000.0;
    s.threadCpuS = threadCpuSeconds();
    s.processCpuS = processCpuSeconds();
    s.frames = m_session->data()->framesIngested();
    s.profilePaints = m_window->profilePaints();
    s.waterfallPaints = m_window->waterfallPaints();
    s.ifPaints = m_window->ifPaints();
    s.displayTicks = m_window->displayTicks();
    s.idleTicks = m_window->ticksWithoutNewFrames();
    if (const MapFeeder *map = m_session->map()) {
        s.mapped = map->counters().mapped;
        s.mapperCpuS = map->workerCpuSeconds();
    }
    if (const MapDock *dock = m_window->mapDock())
        s.mapPaints = dock->view()->paintCount();
    return s;
}

// Measuring starts once what is measured runs: padded frames painted, or frames being mapped.
bool Benchmark::ready()
{
    const auto *data = m_session->data();
    if (const MapFeeder *map = m_session->map())
        return map->counters().mapped > 0 && m_window->mapDock();
    if (!m_applied && m_session->serverConfig()) {
        RadarConfig c = *m_session->serverConfig();
        c.processing.padding = kPadding;
        m_session->apply(c);
        m_applied = true;
    }
    return data->hasData() && data->config().processing.padding == kPadding && data->waterfall().rows() > 10;
}

void Benchmark::poll()
{
    if (!m_measuring) {
        if (ready()) {
            m_start = sample();
            m_measuring = true;
        } else if (m_clock.elapsed() / 1000.0 > kStartTimeoutS) {
            std::fprintf(stderr, "radar-workbench: benchmark: %s within %.0f s (%s)\n",
                         m_session->map() ? "no frame was mapped" : qPrintable(QStringLiteral("no frames with padding %1").arg(kPadding)),
                         kStartTimeoutS, qPrintable(m_session->connection()->stateText()));
            m_exitCode = 1;
            QCoreApplication::exit(1);
        }
        return;
    }
    if (sample().wallS - m_start.wallS >= m_seconds)
        finish();
}

void Benchmark::finish()
{
    m_poll.stop();
    const Sample end = sample();
    const double t = end.wallS - m_start.wallS;
    const auto *data = m_session->data();
    // Scripts read these lines: QString::asprintf prints with the C locale's '.', where
    // printf would follow the user's locale (a Czech session prints "3,5").
    const QString report =
        QString::asprintf("benchmark seconds=%.1f bins=%zu history=%d\n", t, data->spectrumDb().size(), data->waterfall().history()) +
        QString::asprintf("paint_fps profile=%.1f waterfall=%.1f if=%.1f\n", (end.profilePaints - m_start.profilePaints) / t,
                          (end.waterfallPaints - m_start.waterfallPaints) / t, (end.ifPaints - m_start.ifPaints) / t) +
        QString::asprintf("ingest_fps=%.1f dropped=%llu\n", (end.frames - m_start.frames) / t,
                          static_cast<unsigned long long>(data->framesMissed())) +
        QString::asprintf("cpu gui_thread=%.0f%% process=%.0f%% (process includes the embedded simulator server)\n",
                          100.0 * (end.threadCpuS - m_start.threadCpuS) / t, 100.0 * (end.processCpuS - m_start.processCpuS) / t) +
        mapReport(end, t);
    std::fputs(report.toUtf8().constData(), stdout);
    std::fflush(stdout);
    QCoreApplication::exit(0);
}

QString Benchmark::mapReport(const Sample &end, double t) const
{
    const MapFeeder *map = m_session->map();
    if (!map)
        return {};
    const MapFeeder::Counters c = map->counters();
    const double frames = std::max<double>(1, end.mapped - m_start.mapped);
    return QString::asprintf("map frames_per_s=%.1f mapped=%llu queued=%llu without_pose=%llu refused=%llu\n",
                             (end.mapped - m_start.mapped) / t, static_cast<unsigned long long>(c.mapped),
                             static_cast<unsigned long long>(c.queued), static_cast<unsigned long long>(c.noPose),
                             static_cast<unsigned long long>(c.rejected)) +
           // The plots repaint only on ticks that brought a new frame; two ticks close together
           // (the timer catching up) may have none between them.
           QString::asprintf("map paint_fps map=%.1f display_ticks=%.1f ticks_without_new_frames=%.1f\n",
                             (end.mapPaints - m_start.mapPaints) / t, (end.displayTicks - m_start.displayTicks) / t,
                             (end.idleTicks - m_start.idleTicks) / t) +
           // CPU per frame does not depend on how busy the machine is, the rates above do: the
           // frames per CPU second each part could take on a core of its own.
           QString::asprintf("map cpu_ms_per_frame mapper=%.3f gui_thread=%.3f process=%.3f\n", 1000 * (end.mapperCpuS - m_start.mapperCpuS) / frames,
                             1000 * (end.threadCpuS - m_start.threadCpuS) / frames, 1000 * (end.processCpuS - m_start.processCpuS) / frames);
}

} // namespace radar::workbench
