#include "benchmark.h"

#include "mainwindow.h"
#include "session.h"

#include "livedata.h"
#include "waterfallview.h"

#include <QCoreApplication>
#include <QString>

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
    return s;
}

void Benchmark::poll()
{
    const auto *data = m_session->data();
    if (!m_measuring) {
        if (!m_applied && m_session->serverConfig()) {
            RadarConfig c = *m_session->serverConfig();
            c.processing.padding = kPadding;
            m_session->apply(c);
            m_applied = true;
        }
        // Measure only once frames of the padded configuration are painted.
        if (data->hasData() && data->config().processing.padding == kPadding && data->waterfall().rows() > 10) {
            m_start = sample();
            m_measuring = true;
        } else if (m_clock.elapsed() / 1000.0 > kStartTimeoutS) {
            std::fprintf(stderr, "radar-workbench: benchmark: no frames with padding %d within %.0f s (%s)\n", kPadding,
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
                          100.0 * (end.threadCpuS - m_start.threadCpuS) / t, 100.0 * (end.processCpuS - m_start.processCpuS) / t);
    std::fputs(report.toUtf8().constData(), stdout);
    std::fflush(stdout);
    QCoreApplication::exit(0);
}

} // namespace radar::workbench
