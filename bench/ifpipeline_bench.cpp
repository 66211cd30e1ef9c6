// The IF chain against its baseline: a bare FFTW r2c execute of the same length, measured in
// the same run. Goal: the whole chain at 288 costs at most 2x the bare FFT.

#include "detector.h"
#include "fftplan.h"
#include "ifprocessor.h"
#include "physics.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

namespace {

// Capture length -> a configuration that produces it (divider chosen to fit the buffer).
radar::RadarConfig configFor(int samples)
{
    radar::RadarConfig c;
    c.adc.samples = samples;
    c.adc.divider = std::min(8, radar::kCaptureBufferSamples / samples);
    return c;
}

std::vector<std::int16_t> captureWithTargets(int samples)
{
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, 3.0);
    std::vector<std::int16_t> codes(static_cast<std::size_t>(samples));
    for (int n = 0; n < samples; ++n) {
        const double t = static_cast<double>(n) / samples;
        const double v = 600.0 * std::sin(2 * std::numbers::pi * 23.3 * t) + 150.0 * std::sin(2 * std::numbers::pi * 61.7 * t);
        codes[n] = static_cast<std::int16_t>(std::lround(v + noise(rng)));
    }
    return codes;
}

void BM_FftwExecute(benchmark::State &state)
{
    const int n = static_cast<int>(state.range(0));
    radar::FftPlan plan(n);
    radar::FftBuffer<float> in(static_cast<std::size_t>(n));
    radar::FftBuffer<std::complex<float>> out(static_cast<std::size_t>(n / 2 + 1));
    const std::vector<std::int16_t> codes = captureWithTargets(n);
    for (auto _ : state) {
        // FFTW may destroy the input of an r2c transform: refill it as the pipeline does.
        for (int i = 0; i < n; ++i)
            in[i] = codes[i];
        plan.execute(in.data(), out.data());
        benchmark::DoNotOptimize(out.data());
    }
    state.SetItemsProcessed(state.iterations());
}

void BM_IfPipeline(benchmark::State &state)
{
    const int n = static_cast<int>(state.range(0));
    radar::IfProcessor processor(configFor(n));
    radar::Detector detector(processor);
    const std::vector<std::int16_t> codes = captureWithTargets(n);
    std::size_t targets = 0;
    for (auto _ : state) {
        const radar::Spectrum &s = processor.process(codes);
        targets += detector.detect(s).size();
        benchmark::DoNotOptimize(targets);
    }
    state.counters["targets_per_frame"] = static_cast<double>(targets) / static_cast<double>(state.iterations());
    state.SetItemsProcessed(state.iterations());
}

struct ThreadCpuClock {
    using duration = std::chrono::nanoseconds;
    using time_point = std::chrono::time_point<ThreadCpuClock, duration>;
    static time_point now()
    {
        timespec ts{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
        return time_point(duration(static_cast<long long>(ts.tv_sec) * 1000000000LL + ts.tv_nsec));
    }
};

// The ratio itself, with the chain and the bare FFT timed in alternating batches so that the
// machine's load drifts affect both alike: counter pipeline_over_fft is the figure to report.
void BM_IfPipelineOverFft(benchmark::State &state)
{
    const int n = static_cast<int>(state.range(0));
    radar::IfProcessor processor(configFor(n));
    radar::Detector detector(processor);
    radar::FftPlan plan(n);
    radar::FftBuffer<float> in(static_cast<std::size_t>(n));
    radar::FftBuffer<std::complex<float>> out(static_cast<std::size_t>(n / 2 + 1));
    const std::vector<std::int16_t> codes = captureWithTargets(n);
    // Thread CPU time, so that other processes on a busy 2-core box do not count.
    using Clock = ThreadCpuClock;
    Clock::duration pipeline{}, fft{};
    constexpr int kBatch = 200;
    for (auto _ : state) {
        const auto t0 = Clock::now();
        for (int b = 0; b < kBatch; ++b)
            benchmark::DoNotOptimize(detector.detect(processor.process(codes)).size());
        const auto t1 = Clock::now();
        for (int b = 0; b < kBatch; ++b) {
            for (int i = 0; i < n; ++i)
                in[i] = codes[i];
            plan.execute(in.data(), out.data());
            benchmark::DoNotOptimize(out.data());
        }
        const auto t2 = Clock::now();
        pipeline += t1 - t0;
        fft += t2 - t1;
    }
    state.counters["pipeline_over_fft"] = std::chrono::duration<double>(pipeline).count() /
                                          std::chrono::duration<double>(fft).count();
}

} // namespace

BENCHMARK(BM_FftwExecute)->Arg(288)->Arg(2304);
BENCHMARK(BM_IfPipeline)->Arg(288)->Arg(2304);
BENCHMARK(BM_IfPipelineOverFft)->Arg(288)->Arg(2304);
