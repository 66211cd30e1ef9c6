// The simulator against the module it imitates: BM_SimulateAcquisition runs one acquisition of
// the default scene (resources/scenes/default.json, the drive with its sweeper and mover) with
// the thesis configuration; BM_ModuleAcquisitionTime is the baseline, the real module's capture
// time (3.9 ms) spun out on this machine's clock in the same run. The `x_module` counter of
// BM_SimulateAcquisition is that capture time over the simulator's own (CPU) time per
// acquisition; compare it with BM_ModuleAcquisitionTime's time / BM_SimulateAcquisition's.
// Goal: x_module >= 100.

#include "derivedparams.h"
#include "simulator.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

std::string defaultScenePath()
{
    if (const char *env = std::getenv("RADAR_DEFAULT_SCENE"))
        return env;
    return (std::filesystem::path(__FILE__).parent_path().parent_path() / "resources" / "scenes" / "default.json").string();
}

double threadCpuSeconds()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

radar::sim::Scene defaultScene()
{
    radar::sim::Scene scene;
    std::string error;
    if (!radar::sim::loadSceneFile(defaultScenePath(), scene, error))
        throw std::runtime_error(error + " (set RADAR_DEFAULT_SCENE to the default scene)");
    return scene;
}

void BM_ModuleAcquisitionTime(benchmark::State &state)
{
    const radar::DerivedParams d = radar::derive(radar::RadarConfig{});
    const auto capture = std::chrono::duration<double>(d.captureS);
    for (auto _ : state) {
        const auto start = std::chrono::steady_clock::now();
        while (std::chrono::steady_clock::now() - start < capture) {
        }
    }
}
BENCHMARK(BM_ModuleAcquisitionTime)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_SimulateAcquisition(benchmark::State &state)
{
    const radar::RadarConfig config; // thesis Table 4.1
    const radar::DerivedParams d = radar::derive(config);
    radar::sim::Simulator sim(defaultScene());
    std::vector<std::int16_t> codes;
    double t = 0;
    sim.acquire(config, d, t, sim.trajectoryState(t, sim.initialState()), codes); // per-configuration set-up
    const double start = threadCpuSeconds();
    for (auto _ : state) {
        sim.acquire(config, d, t, sim.trajectoryState(t, sim.initialState()), codes);
        benchmark::DoNotOptimize(codes.data());
        t += d.framePeriodS;
        if (t > sim.trajectoryDuration())
            t = 0;
    }
    // captureS * iterations / CPU time: the module's time over ours. CPU time, not wall time,
    // so that other jobs on a shared 2-core box do not count against the simulator.
    const double perAcquisition = (threadCpuSeconds() - start) / static_cast<double>(state.iterations());
    state.counters["x_module"] = d.captureS / perAcquisition;
}
BENCHMARK(BM_SimulateAcquisition)->Unit(benchmark::kMicrosecond);

} // namespace
