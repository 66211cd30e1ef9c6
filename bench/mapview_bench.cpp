// The workbench's live map view (issue 13's goals: a full repaint of a 2000 x 2000-cell map at
// fit-to-window zoom under 16 ms, one frame's tile update under 2 ms). Each figure comes with
// a baseline measured in the same process: a plain QImage fill plus drawImage of a 2000 x 2000
// image into the same 1280 x 800 window; vs_baseline = best iteration / best of 7 baseline runs.

#include "mappainter.h"
#include "mappersource.h"
#include "mapsource.h"
#include "mapviewmodel.h"
#include "mapviewport.h"
#include "snapshotsource.h"

#include "idealprofile.h"

#include <QGuiApplication>
#include <QImage>
#include <QPainter>

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <numbers>

namespace {

using namespace radar;
using namespace radar::widgets;
using Clock = std::chrono::steady_clock;

constexpr int kCells = 2000;
const QSize kWindow(1280, 800);

void ensureGui()
{
    static int argc = 1;
    static char name[] = "radar-bench";
    static char *argv[] = {name, nullptr};
    static std::unique_ptr<QGuiApplication> app = [] {
        qputenv("QT_QPA_PLATFORM", "offscreen");
        return std::make_unique<QGuiApplication>(argc, argv);
    }();
}

double seconds(Clock::time_point a) { return std::chrono::duration<double>(Clock::now() - a).count(); }

// Best of 7: fill the window and draw the whole 2000 x 2000 image scaled into it.
double baselineSeconds()
{
    static const double best = [] {
        QImage src(kCells, kCells, QImage::Format_RGB32), dst(kWindow, QImage::Format_RGB32);
        src.fill(qRgb(222, 205, 170));
        double b = 1e9;
        for (int rep = 0; rep < 7; ++rep) {
            const auto t0 = Clock::now();
            QPainter p(&dst);
            p.fillRect(dst.rect(), Qt::gray);
            const double s = std::min(double(kWindow.width()) / kCells, double(kWindow.height()) / kCells);
            p.drawImage(QRectF(0, 0, kCells * s, kCells * s), src, QRectF(0, 0, kCells, kCells));
            p.end();
            b = std::min(b, seconds(t0));
        }
        return b;
    }();
    return best;
}

// The least disturbed iteration against the least disturbed baseline run: on a loaded 2-core
// box the mean mostly measures the other processes.
void report(benchmark::State &state, double bestSeconds)
{
    const double base = baselineSeconds();
    state.counters["best_ms"] = bestSeconds * 1e3;
    state.counters["baseline_ms"] = base * 1e3;
    state.counters["vs_baseline"] = bestSeconds / base;
}

// A 2000 x 2000-cell map (100 m at 5 cm): rings of every occupancy, scanned from 1..14
// directions, with a 20,000-pose trail.
std::shared_ptr<const mapping::MapSnapshot> bigMap()
{
    static auto s = [] {
        auto m = std::make_shared<mapping::MapSnapshot>();
        m->algorithm = "radar";
        m->width = m->height = kCells;
        m->directionBins = 14;
        const std::size_t n = m->cells();
        m->occupancy.resize(n);
        m->directions.resize(n);
        m->pMin.resize(n);
        for (int y = 0; y < kCells; ++y)
            for (int x = 0; x < kCells; ++x) {
                const std::size_t i = m->index(x, y);
                const double r = std::hypot(x - 1000.0, y - 1000.0);
                m->occupancy[i] = static_cast<float>(0.5 + 0.5 * std::sin(r / 9.0));
                m->directions[i] = static_cast<std::uint8_t>((x / 50 + y / 50) % 15);
                m->pMin[i] = 0.5f / (1 + m->directions[i]);
            }
        for (int i = 0; i < 20000; ++i) {
            const double t = i / 20000.0 * 2 * std::numbers::pi;
            m->trajectory.push_back({50 + 40 * std::cos(t), 50 + 30 * std::sin(3 * t), 0, 0});
        }
        return m;
    }();
    return s;
}

void BM_MapViewFullRepaint(benchmark::State &state)
{
    ensureGui();
    MapViewModel model;
    model.setSource(std::make_shared<SnapshotSource>(bigMap()));
    model.poll();
    // Arg 0: the default layers (occupancy, grid, trail, robot, targets, legend); else a mask of
    // MapLayer bits (1: the occupancy raster alone).
    if (state.range(0) != 0)
        for (MapLayer l : kAllMapLayers)
            model.setLayerVisible(l, (unsigned(state.range(0)) & unsigned(l)) != 0);
    MapViewport view;
    view.setSize(kWindow);
    view.fit(model.contentRect());
    QImage target(kWindow, QImage::Format_RGB32);
    double best = 1e9;
    for (auto _ : state) {
        const auto t0 = Clock::now();
        QPainter p(&target);
        MapPainter(p, model, view).paint();
        p.end();
        best = std::min(best, seconds(t0));
    }
    report(state, best);
}

// One frame's tile update on a 2000 x 2000-cell map: the engine integrates one measurement
// (not timed), the view pulls and recolours the tiles it changed (timed).
void BM_MapViewTileUpdate(benchmark::State &state)
{
    ensureGui();
    mapping::GroundTruth truth;
    for (double y : {20.0, 80.0}) {
        mapping::Surface s;
        s.ax = 0;
        s.bx = 100;
        s.ay = s.by = y;
        s.transmittanceDb = -30;
        truth.push_back(s);
    }
    mapping::IdealProfiler profiler(truth, {});
    auto mapper = std::shared_ptr<mapping::Mapper>(mapping::makeMapper(mapping::Algorithm::Radar, {}));
    std::string error;
    mapper->integrate(profiler.measure({1, 1, 0, 45}), error);
    mapper->integrate(profiler.measure({98, 98, 0, 225}), error);
    MapViewModel model;
    model.setSource(std::make_shared<MapperSource>(mapper));
    model.poll();
    int i = 0;
    double best = 1e9;
    std::size_t tiles = 0;
    for (auto _ : state) {
        state.PauseTiming();
        const double t = (i++ % 400) / 400.0;
        mapper->integrate(profiler.measure({10 + 80 * t, 50, 0, 90 + 60 * std::sin(i / 6.0)}), error);
        state.ResumeTiming();
        const auto t0 = Clock::now();
        model.poll();
        best = std::min(best, seconds(t0));
        tiles += model.lastPollTiles();
    }
    state.counters["cells"] = double(mapper->cellCount());
    state.counters["tiles_per_update"] = double(tiles) / double(state.iterations());
    report(state, best);
}

} // namespace

BENCHMARK(BM_MapViewFullRepaint)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_MapViewTileUpdate)->Unit(benchmark::kMillisecond)->UseRealTime();
