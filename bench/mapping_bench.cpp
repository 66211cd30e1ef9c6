// The mapping engine at 5 cm cells with a 25 m range: measurements per second (goal: at least
// 2,000 on one core, for the thesis' algorithm and the focused one), against two baselines
// measured in the same run - a plain pass over the same beam cells (the iteration alone, one add per cell) and the log-odds Bayes filter. The
// main case keeps every beam alive to 25 m (worst case); the *Room cases show a hall drive.

#include "beamiterator.h"
#include "idealprofile.h"
#include "mapper.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace {

using namespace radar::mapping;

// A drive along a corridor of walls, the sensor sweeping; a far wall at 24.9 m keeps every
// beam alive to the full 25 m (the worst case: nothing ends the iteration early).
const std::vector<Measurement> &measurements()
{
    static const std::vector<Measurement> ms = [] {
        GroundTruth truth;
        Surface far;
        far.ax = -100;
        far.ay = 24.9;
        far.bx = 100;
        far.by = 24.9;
        far.transmittanceDb = -40;
        truth.push_back(far);
        Surface glass = far;
        glass.ay = glass.by = 8.0;
        glass.transmittanceDb = -2.7;
        glass.visibilityDeg = 18;
        truth.push_back(glass);
        IdealProfileOptions o;
        o.bins = 145;
        o.jitterDb = 2.0;
        IdealProfiler prof(truth, o);
        std::vector<Measurement> out;
        for (int i = 0; i < 256; ++i) {
            const double t = i / 50.0;
            out.push_back(prof.measure({t * 1.0, 0.0, 1.0, 90.0 + 10.0 * std::sin(2 * std::numbers::pi * t / 4.0)}));
        }
        return out;
    }();
    return ms;
}

// A typical indoor drive: a 14 m x 9 m hall (the entrance-hall scene's outline) driven along
// with the sensor facing the far wall; beams end at the wall, as they do in rooms.
const std::vector<Measurement> &roomMeasurements()
{
    static const std::vector<Measurement> ms = [] {
        GroundTruth truth;
        const double c[5][2] = {{0, 0}, {14, 0}, {14, 9}, {0, 9}, {0, 0}};
        for (int i = 0; i < 4; ++i) {
            Surface s;
            s.ax = c[i][0];
            s.ay = c[i][1];
            s.bx = c[i + 1][0];
            s.by = c[i + 1][1];
            s.transmittanceDb = -8.3;
            truth.push_back(s);
        }
        IdealProfileOptions o;
        o.jitterDb = 2.0;
        IdealProfiler prof(truth, o);
        std::vector<Measurement> out;
        for (int i = 0; i < 256; ++i) {
            const double t = i / 25.6;
            out.push_back(prof.measure({2.0 + t, 1.5, 1.0, 90.0 + 30.0 * std::sin(2 * std::numbers::pi * t / 4.0)}));
        }
        return out;
    }();
    return ms;
}

MappingParams params(bool exact)
{
    MappingParams p;
    p.resolutionM = 0.05;
    p.rangeMaxM = 25.0;
    p.exactArc = exact;
    return p;
}

void mapAll(benchmark::State &state, Algorithm algorithm, bool exact, bool room = false)
{
    const auto &ms = room ? roomMeasurements() : measurements();
    auto mapper = makeMapper(algorithm, params(exact));
    std::string error;
    for (const Measurement &m : ms) // warm up: the grid has grown to the drive's extent
        mapper->integrate(m, error);
    std::size_t i = 0;
    for (auto _ : state) {
        mapper->integrate(ms[i], error);
        i = (i + 1) % ms.size();
    }
    state.SetItemsProcessed(state.iterations());
    state.counters["measurements_per_s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_MapRadarLine(benchmark::State &state) { mapAll(state, Algorithm::Radar, false); }
void BM_MapRadarExactArc(benchmark::State &state) { mapAll(state, Algorithm::Radar, true); }
void BM_MapLogOdds(benchmark::State &state) { mapAll(state, Algorithm::LogOdds, false); }
void BM_MapRadarRoom(benchmark::State &state) { mapAll(state, Algorithm::Radar, false, true); }
// The focused algorithm on the same beams: the bearing fit per echo plus the free carve.
void BM_MapFocusedLine(benchmark::State &state) { mapAll(state, Algorithm::Focused, false); }
void BM_MapFocusedRoom(benchmark::State &state) { mapAll(state, Algorithm::Focused, false, true); }
void BM_MapLogOddsRoom(benchmark::State &state) { mapAll(state, Algorithm::LogOdds, false, true); }

// The baseline: the same beam's cells visited with one add each and no interpretation.
void BM_PlainGridPass(benchmark::State &state)
{
    const auto &ms = measurements();
    MapGrid grid(0.05, 64, MapGrid::Occupancy, 0.5f);
    std::vector<BeamShape> beams;
    for (const Measurement &m : ms) {
        BeamShape b;
        b.sx = m.pose.x;
        b.sy = m.pose.y;
        b.headingRad = m.pose.headingDeg * std::numbers::pi / 180.0;
        b.halfWidthRad = 13.0 * std::numbers::pi / 180.0;
        b.rEnd = 25.0;
        grid.ensure(beamBox(b, 0.05));
        beams.push_back(b);
    }
    float *occ = grid.occupancy().data();
    std::size_t i = 0, cells = 0;
    for (auto _ : state) {
        forEachBeamCell(grid, beams[i], [&](std::size_t c, float r, float, float) {
            occ[c] += r;
            ++cells;
        });
        i = (i + 1) % beams.size();
    }
    benchmark::DoNotOptimize(occ[0]);
    state.SetItemsProcessed(state.iterations());
    state.counters["measurements_per_s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
    state.counters["cells_per_measurement"] = double(cells) / double(state.iterations());
}

} // namespace

BENCHMARK(BM_PlainGridPass)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MapLogOdds)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MapRadarLine)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MapRadarExactArc)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MapLogOddsRoom)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MapRadarRoom)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MapFocusedLine)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MapFocusedRoom)->Unit(benchmark::kMicrosecond);
